# app/: the only place that composes. The command-line argument parser shared by the
# executables (args/), the command-line commands (cli/), the console's main window and its
# wiring (console/), and the controller process (controller/).
set(CMAKE_AUTOMOC ON)

needlesteer_component(needlesteer_app_args args)
needlesteer_component(needlesteer_app_console console LIBS
    needlesteer_app_args needlesteer_widgets needlesteer_hw needlesteer_core
    Qt5::Widgets Qt5::Charts Qt5::Concurrent)
needlesteer_component(needlesteer_app_cli cli LIBS
    needlesteer_app_args needlesteer_sim needlesteer_widgets_review needlesteer_hw
    needlesteer_core Qt5::Widgets)

add_library(needlesteer_app INTERFACE)
target_link_libraries(needlesteer_app INTERFACE needlesteer_app_cli needlesteer_app_console)

add_executable(needlesteer main.cpp $<TARGET_OBJECTS:needlesteer_resources>)
target_link_libraries(needlesteer PRIVATE needlesteer_app)
needlesteer_warnings(needlesteer)
install(TARGETS needlesteer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The controller process: the steering control over a robot backend and the link; no Qt.
file(GLOB controller_sources CONFIGURE_DEPENDS controller/*.cpp)
add_executable(needlesteer-controller ${controller_sources})
needlesteer_include_root(needlesteer-controller controller)
target_include_directories(needlesteer-controller PRIVATE "${NEEDLESTEER_INCLUDE_ROOT}")
target_link_libraries(needlesteer-controller PRIVATE
    needlesteer_app_args needlesteer_hw_robot needlesteer_hw_simulated needlesteer_hw_link
    needlesteer_hw_recording needlesteer_core_scenario)
needlesteer_warnings(needlesteer-controller)
install(TARGETS needlesteer-controller RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
