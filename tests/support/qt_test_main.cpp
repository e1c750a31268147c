#include <gtest/gtest.h>
#include <QApplication>

// GoogleTest main for widget and console tests: one QApplication for the whole binary.
// The tests never need a real display: the offscreen platform is the default here, also
// when the build lists the tests (gtest_discover_tests runs the binary without ctest's
// environment).
int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
