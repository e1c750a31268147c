#include <QApplication>
#include <QTest>
#include <gtest/gtest.h>

#include "app/console/main_window.h"
#include "core/common/version.h"

namespace {

TEST(MainWindow, OpensWithTitleNamingTheVersion) {
    needlesteer::console::MainWindow window;
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    EXPECT_TRUE(window.windowTitle().contains(QString::fromUtf8(needlesteer::kVersion)));
    EXPECT_GE(window.width(), 800);
}

}  // namespace
