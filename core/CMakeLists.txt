# core/: the algorithms, pure C++17 on Eigen, OpenCV and the standard library. No Qt.
# Each subfolder is one component library; needlesteer_core is the folder's target and
# links them all. The links below are the only dependencies between the components.
needlesteer_component(needlesteer_core_common    common    LIBS Eigen3::Eigen)
needlesteer_component(needlesteer_core_geometry  geometry  LIBS needlesteer_core_common)
needlesteer_component(needlesteer_core_scenario  scenario  LIBS needlesteer_core_geometry nlohmann_json::nlohmann_json)
needlesteer_component(needlesteer_core_needle    needle    LIBS needlesteer_core_geometry)
needlesteer_component(needlesteer_core_planning  planning  LIBS needlesteer_core_scenario needlesteer_core_needle)
needlesteer_component(needlesteer_core_kinematics kinematics LIBS needlesteer_core_common)
needlesteer_component(needlesteer_core_control   control   LIBS needlesteer_core_kinematics needlesteer_core_planning)
needlesteer_component(needlesteer_core_vision    vision    LIBS needlesteer_core_geometry needlesteer_core_needle ${OpenCV_LIBS})
needlesteer_component(needlesteer_core_session   session   LIBS needlesteer_core_control needlesteer_core_scenario needlesteer_core_vision SQLite::SQLite3 nlohmann_json::nlohmann_json)

target_include_directories(needlesteer_core_vision SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})

add_library(needlesteer_core INTERFACE)
target_link_libraries(needlesteer_core INTERFACE
    needlesteer_core_common needlesteer_core_geometry needlesteer_core_scenario
    needlesteer_core_needle needlesteer_core_planning needlesteer_core_kinematics
    needlesteer_core_control needlesteer_core_vision needlesteer_core_session)
