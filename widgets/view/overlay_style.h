#pragma once

#include <QColor>

// The plane view's colours, chosen for a dark console that an operator watches for hours:
// muted surroundings, one saturated colour per meaning, plan and tips the brightest.
namespace needlesteer::widgets::overlay_style {

inline QColor canvas() {
    return {0x1b, 0x1e, 0x23};
}
inline QColor phantom() {
    return {0x9a, 0xa5, 0xa8};
}  // plastisol gel, seen on camera
inline QColor phantomGrid() {
    return {0x86, 0x91, 0x95};
}
inline QColor outsideWorkspace() {
    return {0x10, 0x12, 0x16, 150};
}
inline QColor workspace() {
    return {0x4f, 0xc3, 0xf7};
}
inline QColor obstacleFill() {
    return {0xd9, 0x5d, 0x4a, 150};
}
inline QColor obstacleEdge() {
    return {0xff, 0x8a, 0x70};
}
inline QColor margin() {
    return {0xff, 0x8a, 0x70, 170};
}
inline QColor entry() {
    return {0x66, 0xbb, 0x6a};
}
inline QColor target() {
    return {0xff, 0xd5, 0x4f};
}
inline QColor plan() {
    return {0x29, 0xb6, 0xf6};
}
inline QColor planInvalid() {
    return {0xff, 0x70, 0x43};
}
inline QColor earlierPlan() {
    return {0xcf, 0xd8, 0xdc, 110};
}
inline QColor tree() {
    return {0xe0, 0xe0, 0xe0, 55};
}
inline QColor needle() {
    return {0x26, 0x32, 0x38};
}
inline QColor predictedTip() {
    return {0xff, 0xb7, 0x4d};
}
inline QColor measuredTip() {
    return {0xe0, 0x40, 0xfb};
}
inline QColor trackerRegion() {
    return {0xe0, 0x40, 0xfb, 170};  // the tracked tip's colour, fainter
}
inline QColor selection() {
    return {0xff, 0xff, 0xff};
}
inline QColor gesture() {
    return {0xff, 0xff, 0xff, 220};
}
inline QColor hudText() {
    return {0xec, 0xef, 0xf1};
}
inline QColor hudBackground() {
    return {0x1b, 0x1e, 0x23, 200};
}

}  // namespace needlesteer::widgets::overlay_style
