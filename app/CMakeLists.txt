# app/: the only place that composes. The command-line commands (cli/), the console's main
# window and its wiring (console/), the headless closed-loop simulation (sim/), and the
# controller process (controller/).
set(CMAKE_AUTOMOC ON)

file(GLOB app_sources CONFIGURE_DEPENDS cli/*.cpp console/*.cpp sim/*.cpp)
add_library(needlesteer_app STATIC ${app_sources})
target_include_directories(needlesteer_app PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(needlesteer_app PUBLIC
    needlesteer_widgets needlesteer_hw needlesteer_core Qt5::Widgets Qt5::Charts Qt5::Concurrent)
needlesteer_warnings(needlesteer_app)

add_executable(needlesteer main.cpp $<TARGET_OBJECTS:needlesteer_resources>)
target_link_libraries(needlesteer PRIVATE needlesteer_app)
needlesteer_warnings(needlesteer)
install(TARGETS needlesteer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

file(GLOB controller_sources CONFIGURE_DEPENDS controller/*.cpp)
if(controller_sources)
    # The option parser is the command-line commands' (it has no Qt); the rest is hw and core.
    add_executable(needlesteer-controller ${controller_sources} cli/arguments.cpp)
    target_link_libraries(needlesteer-controller PRIVATE needlesteer_hw needlesteer_core)
    needlesteer_warnings(needlesteer-controller)
    install(TARGETS needlesteer-controller RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
