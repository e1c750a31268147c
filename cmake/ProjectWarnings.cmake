# Warnings as errors for the project's own code only: third-party headers come in as
# system includes and do not trip them.
function(needlesteer_warnings target)
    target_compile_options(${target} PRIVATE
        -Wall -Wextra -Wpedantic -Wnon-virtual-dtor -Woverloaded-virtual -Wcast-align
        -Wmissing-declarations -Werror)
endfunction()

# A component library made of every .cpp in one folder. Folders are small and have one
# purpose each, so globbing keeps the build files out of every change that adds a file.
# A folder that holds only headers so far becomes an INTERFACE library.
#
# Each component exposes its own include root and nothing else: the build tree holds
# include/<target>/<folder>, a link to the component's folder (e.g.
# include/needlesteer_core_planning/core/planning), and that root is the component's only
# include directory. A header is found through the roots of the components a target links,
# so a core/ file that includes hw/, or a component that includes one it does not link,
# fails to compile instead of working by accident.
function(needlesteer_include_root name dir)
    get_filename_component(folder "${dir}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    file(RELATIVE_PATH rel "${PROJECT_SOURCE_DIR}" "${folder}")
    set(root "${PROJECT_BINARY_DIR}/include/${name}")
    get_filename_component(parent "${root}/${rel}" DIRECTORY)
    file(MAKE_DIRECTORY "${parent}")
    if(NOT EXISTS "${root}/${rel}")
        file(CREATE_LINK "${folder}" "${root}/${rel}" SYMBOLIC)
    endif()
    set(NEEDLESTEER_INCLUDE_ROOT "${root}" PARENT_SCOPE)
endfunction()

function(needlesteer_component name dir)
    cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
    file(GLOB sources CONFIGURE_DEPENDS "${dir}/*.cpp")
    needlesteer_include_root(${name} ${dir})
    if(sources)
        add_library(${name} STATIC ${sources})
        target_include_directories(${name} PUBLIC "${NEEDLESTEER_INCLUDE_ROOT}")
        target_link_libraries(${name} PUBLIC ${ARG_LIBS})
        needlesteer_warnings(${name})
    else()
        add_library(${name} INTERFACE)
        target_include_directories(${name} INTERFACE "${NEEDLESTEER_INCLUDE_ROOT}")
        target_link_libraries(${name} INTERFACE ${ARG_LIBS})
    endif()
endfunction()
