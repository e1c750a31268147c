# sim/: the simulator as a library, Qt-free: the simulated world (the rig stepped in
# simulated time, the simulated camera and tracking, the simulated operator, the scenario's
# events and injected faults) around the insertion procedure the console runs. `needlesteer
# simulate`, `soak` and scripts/results.sh run it.
needlesteer_component(needlesteer_sim . LIBS
    needlesteer_core needlesteer_hw_robot needlesteer_hw_simulated needlesteer_hw_camera
    needlesteer_hw_recording nlohmann_json::nlohmann_json)
