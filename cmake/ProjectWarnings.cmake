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
function(needlesteer_component name dir)
    cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
    file(GLOB sources CONFIGURE_DEPENDS "${dir}/*.cpp")
    if(sources)
        add_library(${name} STATIC ${sources})
        target_include_directories(${name} PUBLIC
            "${PROJECT_SOURCE_DIR}" "${PROJECT_BINARY_DIR}/generated")
        target_link_libraries(${name} PUBLIC ${ARG_LIBS})
        needlesteer_warnings(${name})
    else()
        add_library(${name} INTERFACE)
        target_include_directories(${name} INTERFACE
            "${PROJECT_SOURCE_DIR}" "${PROJECT_BINARY_DIR}/generated")
        target_link_libraries(${name} INTERFACE ${ARG_LIBS})
    endif()
endfunction()
