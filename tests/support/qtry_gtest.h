#pragma once

// QtTest's QTRY_VERIFY and QTRY_COMPARE report a failure to QTestLib and `return`: outside a
// QTest::qExec run nothing reads that report, so under GoogleTest a wait that timed out
// passed silently and skipped the rest of the test (found 2026-12-15; every GUI test up to
// then could have passed without its checks). Every Qt test executable is compiled with this
// header forced in first (tests/CMakeLists.txt), so the same names fail through GoogleTest.
// The expression is evaluated again on every step, as QtTest's: no side effects in it.
#include <gtest/gtest.h>
#include <QElapsedTimer>
#include <QTest>

#undef QTRY_VERIFY_WITH_TIMEOUT
#undef QTRY_VERIFY
#undef QTRY_COMPARE_WITH_TIMEOUT
#undef QTRY_COMPARE

#define QTRY_VERIFY_WITH_TIMEOUT(expr, timeout_ms)                                  \
    do {                                                                            \
        QElapsedTimer ns_try_clock_;                                                \
        ns_try_clock_.start();                                                      \
        while (!(expr) && ns_try_clock_.elapsed() < (timeout_ms)) {                 \
            QTest::qWait(10);                                                       \
        }                                                                           \
        ASSERT_TRUE(expr) << "still false after " << (timeout_ms) << " ms: " #expr; \
    } while (false)

#define QTRY_VERIFY(expr) QTRY_VERIFY_WITH_TIMEOUT(expr, 5000)

#define QTRY_COMPARE_WITH_TIMEOUT(actual, expected, timeout_ms)                        \
    do {                                                                               \
        QElapsedTimer ns_try_clock_;                                                   \
        ns_try_clock_.start();                                                         \
        while (!((actual) == (expected)) && ns_try_clock_.elapsed() < (timeout_ms)) {  \
            QTest::qWait(10);                                                          \
        }                                                                              \
        ASSERT_TRUE((actual) == (expected))                                            \
            << "not equal after " << (timeout_ms) << " ms: " #actual " == " #expected; \
    } while (false)

#define QTRY_COMPARE(actual, expected) QTRY_COMPARE_WITH_TIMEOUT(actual, expected, 5000)
