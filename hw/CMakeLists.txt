# hw/: what touches the world. Robot interface and backends (robot/), camera sources
# (camera/), the real-time loop runner (rt/), the OpenIGTLink controller link (link/).
# Depends on core only, never on Qt widgets.
needlesteer_component(needlesteer_hw_rt     rt     LIBS needlesteer_core Threads::Threads)
needlesteer_component(needlesteer_hw_robot  robot  LIBS needlesteer_core needlesteer_hw_rt)
needlesteer_component(needlesteer_hw_camera camera LIBS needlesteer_core ${OpenCV_LIBS} Threads::Threads)
needlesteer_component(needlesteer_hw_link   link   LIBS needlesteer_core needlesteer_hw_robot OpenIGTLink::OpenIGTLink)
needlesteer_component(needlesteer_hw_recording recording LIBS needlesteer_core needlesteer_hw_rt Threads::Threads)

add_library(needlesteer_hw INTERFACE)
target_link_libraries(needlesteer_hw INTERFACE
    needlesteer_hw_rt needlesteer_hw_robot needlesteer_hw_camera needlesteer_hw_link
    needlesteer_hw_recording)
