# widgets/: reusable Qt widgets over core types. No hardware, no threads of their own.
set(CMAKE_AUTOMOC ON)
set(qt_libs Qt5::Widgets Qt5::Charts)
needlesteer_component(needlesteer_widgets_common      common      LIBS needlesteer_core ${qt_libs})
needlesteer_component(needlesteer_widgets_view        view        LIBS needlesteer_widgets_common)
needlesteer_component(needlesteer_widgets_plots       plots       LIBS needlesteer_widgets_common)
needlesteer_component(needlesteer_widgets_calibration calibration LIBS needlesteer_widgets_common Qt5::Concurrent)
needlesteer_component(needlesteer_widgets_review      review      LIBS needlesteer_widgets_common)

add_library(needlesteer_widgets INTERFACE)
target_link_libraries(needlesteer_widgets INTERFACE
    needlesteer_widgets_common needlesteer_widgets_view needlesteer_widgets_plots
    needlesteer_widgets_calibration needlesteer_widgets_review)
