# bench/: benchmarks that print figures (and ratios against the named peers). Never run by
# ctest; see README "Benchmarks". Each <name>_bench.cpp is one executable bench_<name>.
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp")
foreach(source ${bench_sources})
    get_filename_component(stem "${source}" NAME_WE)
    string(REGEX REPLACE "_bench$" "" stem "${stem}")
    add_executable(bench_${stem} "${source}")
    target_link_libraries(bench_${stem} PRIVATE needlesteer_hw needlesteer_core benchmark::benchmark)
    target_compile_definitions(bench_${stem} PRIVATE
        NEEDLESTEER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    needlesteer_warnings(bench_${stem})
endforeach()

# Peers for comparison, linked only where found (scripts/debian-packages.txt installs them).
if(TARGET bench_planner AND ompl_FOUND)
    target_include_directories(bench_planner SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
    target_link_libraries(bench_planner PRIVATE ${OMPL_LIBRARIES})
    target_compile_definitions(bench_planner PRIVATE NEEDLESTEER_HAVE_OMPL=1)
endif()
if(TARGET bench_control AND orocos_kdl_FOUND)
    target_include_directories(bench_control SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
    target_link_libraries(bench_control PRIVATE ${orocos_kdl_LIBRARIES})
    target_compile_definitions(bench_control PRIVATE NEEDLESTEER_HAVE_KDL=1)
endif()

if(TARGET bench_control AND TARGET needlesteer_kdl_parser)
    target_link_libraries(bench_control PRIVATE needlesteer_kdl_parser)
    target_compile_definitions(bench_control PRIVATE NEEDLESTEER_HAVE_KDL_PARSER=1)
endif()

# The console view's paint cost needs the widgets (Qt offscreen platform).
if(TARGET bench_view)
    target_link_libraries(bench_view PRIVATE needlesteer_widgets_view needlesteer_widgets_calibration)
endif()

# The closed-loop simulation's speed (sim/).
if(TARGET bench_simulation)
    target_link_libraries(bench_simulation PRIVATE needlesteer_sim)
endif()
