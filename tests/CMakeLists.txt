# tests/ mirrors the source tree: every folder tests/<area>/<component>/ with *_test.cpp
# files becomes one GoogleTest executable test_<area>_<component>, each test case its own
# ctest entry. Labels: `unit` (core and hw: also run under the asan preset), `app` (the
# simulation and commands, headless), `cli` (the real executable), `gui` (Qt, offscreen),
# `packaging`.
set(CMAKE_AUTOMOC ON)

# Tests may include any header of the project (and tests/support/): they test every layer.
add_library(needlesteer_test_support INTERFACE)
target_include_directories(needlesteer_test_support INTERFACE "${PROJECT_SOURCE_DIR}")
target_compile_definitions(needlesteer_test_support INTERFACE
    NEEDLESTEER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    NEEDLESTEER_TEST_RESOURCES="${CMAKE_CURRENT_SOURCE_DIR}/resources"
    NEEDLESTEER_BINARY_DIR="${PROJECT_BINARY_DIR}")

# Qt tests get a main() that creates the QApplication (support/qt_test_main.cpp).
add_library(needlesteer_qt_test_main STATIC support/qt_test_main.cpp)
target_link_libraries(needlesteer_qt_test_main PUBLIC GTest::gtest Qt5::Widgets Qt5::Test)

function(needlesteer_test_folder folder label)
    file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp")
    if(NOT sources)
        return()
    endif()
    string(REPLACE "/" "_" name "test_${folder}")
    add_executable(${name} ${sources})
    target_link_libraries(${name} PRIVATE needlesteer_test_support ${ARGN})
    needlesteer_warnings(${name})
    set(env "")
    if(label STREQUAL "gui")
        set(env "QT_QPA_PLATFORM=offscreen")
        # QtTest's QTRY_* fail silently under GoogleTest: these fail through it.
        target_compile_options(${name} PRIVATE
            -include "${CMAKE_CURRENT_SOURCE_DIR}/support/qtry_gtest.h")
    endif()
    gtest_discover_tests(${name}
        TEST_PREFIX "${folder}/"
        PROPERTIES LABELS ${label} ENVIRONMENT "${env}" TIMEOUT 300
        DISCOVERY_TIMEOUT 60)
    set_property(GLOBAL APPEND PROPERTY NEEDLESTEER_TESTS_${label} ${name})
endfunction()

foreach(component common geometry scenario scenario_generation needle planning kinematics arm control vision session procedure)
    needlesteer_test_folder(core/${component} unit needlesteer_core GTest::gtest_main GTest::gmock)
endforeach()
if(TARGET test_core_arm AND TARGET needlesteer_kdl_parser)
    target_link_libraries(test_core_arm PRIVATE needlesteer_kdl_parser)
    target_compile_definitions(test_core_arm PRIVATE NEEDLESTEER_HAVE_KDL_PARSER=1)
endif()
foreach(component rt robot simulated camera link recording config)
    # The hw tests drive the simulated rig with the shipped arms (core/arm) too.
    needlesteer_test_folder(hw/${component} unit needlesteer_hw needlesteer_core_arm
        GTest::gtest_main GTest::gmock)
endforeach()
# Robot plugins for the loader's tests (tests/hw/robot/plugins/), the simulated arm's plugin,
# and the plugin template a lab copies (examples/robot-plugin/), all loaded by test_hw_robot.
foreach(plugin failing_plugin future_abi_plugin not_a_plugin)
    add_library(test_${plugin} MODULE hw/robot/plugins/${plugin}.cpp)
    target_link_libraries(test_${plugin} PRIVATE needlesteer_hw_robot)
    set_target_properties(test_${plugin} PROPERTIES CXX_VISIBILITY_PRESET hidden)
    needlesteer_warnings(test_${plugin})
    add_dependencies(test_hw_robot test_${plugin})
    string(TOUPPER "${plugin}" upper)
    target_compile_definitions(test_hw_robot PRIVATE
        NEEDLESTEER_TEST_${upper}="$<TARGET_FILE:test_${plugin}>")
endforeach()
add_library(test_robot_plugin_template MODULE
    ${PROJECT_SOURCE_DIR}/examples/robot-plugin/my_arm_plugin.cpp)
target_link_libraries(test_robot_plugin_template PRIVATE needlesteer_hw_robot)
set_target_properties(test_robot_plugin_template PROPERTIES CXX_VISIBILITY_PRESET hidden)
needlesteer_warnings(test_robot_plugin_template)
add_dependencies(test_hw_robot test_robot_plugin_template needlesteer_robot_simulated)
target_compile_definitions(test_hw_robot PRIVATE
    NEEDLESTEER_TEST_TEMPLATE_PLUGIN="$<TARGET_FILE:test_robot_plugin_template>"
    NEEDLESTEER_SIMULATED_ARM_PLUGIN="$<TARGET_FILE:needlesteer_robot_simulated>")
foreach(component common view plots calibration review)
    needlesteer_test_folder(widgets/${component} gui needlesteer_widgets needlesteer_qt_test_main)
endforeach()
needlesteer_test_folder(app gui needlesteer_app needlesteer_qt_test_main
    $<TARGET_OBJECTS:needlesteer_resources>)
# The console with robot.backend "plugin" (tests/app/plugin_console_test.cpp).
add_dependencies(test_app needlesteer_robot_simulated test_failing_plugin
    test_robot_plugin_template)
target_compile_definitions(test_app PRIVATE
    NEEDLESTEER_SIMULATED_ARM_PLUGIN="$<TARGET_FILE:needlesteer_robot_simulated>"
    NEEDLESTEER_TEST_FAILING_PLUGIN="$<TARGET_FILE:test_failing_plugin>"
    NEEDLESTEER_TEST_TEMPLATE_PLUGIN="$<TARGET_FILE:test_robot_plugin_template>")
# The headless closed-loop simulation (sim/, core and hw only) and the commands (app/cli,
# the whole application): no display. Label `app`: the commands would rebuild the console
# under the sanitizers, and the simulations' long closed loops (minutes of simulated time
# each) would take the asan run past its budget; the procedure they run is covered there by
# tests/core/procedure and the rig by tests/hw.
needlesteer_test_folder(sim app needlesteer_sim GTest::gtest_main)
needlesteer_test_folder(app/cli app needlesteer_app GTest::gtest_main)

# The robustness suite (tests/robustness): every reader and command on the classes of bad
# input, through the commands' error boundary. Label `unit`, so the asan run takes it: it
# links the display-free commands (needlesteer_app_commands), not the console.
needlesteer_test_folder(robustness unit needlesteer_app_commands GTest::gtest_main)

# The controller process (app/controller), run as a child process on 127.0.0.1.
if(TARGET needlesteer-controller)
    needlesteer_test_folder(app_controller unit needlesteer_hw needlesteer_core GTest::gtest_main)
    add_dependencies(test_app_controller needlesteer-controller)
    add_dependencies(test_app needlesteer-controller)  # tests/app/remote_console_test.cpp
    target_compile_definitions(test_app PRIVATE
        NEEDLESTEER_CONTROLLER_EXE="$<TARGET_FILE:needlesteer-controller>")
    # The controller over robot plugins (tests/app_controller/plugin_controller_test.cpp).
    target_compile_definitions(test_app_controller PRIVATE
        NEEDLESTEER_CONTROLLER_EXE="$<TARGET_FILE:needlesteer-controller>"
        NEEDLESTEER_SIMULATED_ARM_PLUGIN="$<TARGET_FILE:needlesteer_robot_simulated>"
        NEEDLESTEER_TEST_TEMPLATE_PLUGIN="$<TARGET_FILE:test_robot_plugin_template>"
        NEEDLESTEER_TEST_FAILING_PLUGIN="$<TARGET_FILE:test_failing_plugin>"
        NEEDLESTEER_TEST_FUTURE_ABI_PLUGIN="$<TARGET_FILE:test_future_abi_plugin>"
        NEEDLESTEER_TEST_NOT_A_PLUGIN="$<TARGET_FILE:test_not_a_plugin>")
    add_dependencies(test_app_controller needlesteer_robot_simulated test_robot_plugin_template
        test_failing_plugin test_future_abi_plugin test_not_a_plugin)
endif()

# The command-line surface, through the real executable.
add_test(NAME cli/version COMMAND needlesteer --version)
set_tests_properties(cli/version PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "^needlesteer [0-9]+\\.[0-9]+\\.[0-9]+")
add_test(NAME cli/help COMMAND needlesteer --help)
set_tests_properties(cli/help PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "Usage: needlesteer")
add_test(NAME cli/unknown_command COMMAND needlesteer frobnicate)
set_tests_properties(cli/unknown_command PROPERTIES LABELS cli WILL_FAIL TRUE)

# `needlesteer plan`: a bad scenario file exits 2, prints nothing on stdout and one
# line on stderr naming the key path; a valid one prints one JSON object per run and a summary;
# a start inside an obstacle fails (exit 1) with its reason.
add_test(NAME cli/plan_bad_scenario_exits_2 COMMAND sh -c
    "\"$0\" plan \"$1\" >plan_bad.out 2>plan_bad.err; s=$?; test $s -eq 2 && test ! -s plan_bad.out && test $(wc -l <plan_bad.err) -eq 1 && grep -q 'obstacles\\[2\\].circle.radius: expected a number in \\[0, 10000\\], got -3' plan_bad.err"
    $<TARGET_FILE:needlesteer> ${CMAKE_CURRENT_SOURCE_DIR}/resources/scenarios/bad-negative-radius.json)
add_test(NAME cli/plan_json_runs COMMAND needlesteer plan
    ${PROJECT_SOURCE_DIR}/resources/scenarios/obstacle-detour.json --json --runs 3 --seed 5)
set_tests_properties(cli/plan_json_runs PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION
    "\"seed\":7,\"success\":true.*\n{\"summary\":true,\"runs\":3,\"success_rate\":1\\.0,")
add_test(NAME cli/plan_entry_in_obstacle_exits_1 COMMAND sh -c
    "\"$0\" plan \"$1\" --json >plan_entry.out; s=$?; test $s -eq 1 && grep -q '\"reason\":\"entry_in_obstacle\"' plan_entry.out"
    $<TARGET_FILE:needlesteer> ${CMAKE_CURRENT_SOURCE_DIR}/resources/scenarios/entry-in-obstacle.json)
set_tests_properties(cli/plan_bad_scenario_exits_2 cli/plan_entry_in_obstacle_exits_1
    PROPERTIES LABELS cli)

# `needlesteer scenario`: two generated scenarios (a development seed), both of which `scenario
# check` and `plan` find solvable; an existing file is refused without --force.
add_test(NAME cli/scenario_generate_and_check COMMAND sh -c
    "rm -rf scenario_gen && \"$0\" scenario generate --count 2 --seed 23 --out scenario_gen >/dev/null && \"$0\" scenario check scenario_gen/gen-23-0000.json scenario_gen/gen-23-0001.json && \"$0\" plan scenario_gen/gen-23-0001.json >/dev/null && ! \"$0\" scenario generate --count 2 --seed 23 --out scenario_gen 2>scenario_gen.err && grep -q 'gen-23-0000.json exists' scenario_gen.err"
    $<TARGET_FILE:needlesteer>)
set_tests_properties(cli/scenario_generate_and_check PROPERTIES LABELS cli TIMEOUT 120
    PASS_REGULAR_EXPRESSION "gen-23-0001.json: solvable, ")

# The console refuses a bad rig configuration or scenario with one line and exit 2, before
# any window opens: a device as the configuration, an out-of-range scenario.
add_test(NAME cli/console_bad_files_exit_2 COMMAND sh -c
    "\"$0\" --config /dev/zero 2>console_bad.err; r=$?; test $r -eq 2 && grep -q '/dev/zero: a character device; expected a regular rig configuration file' console_bad.err && \"$0\" \"$1\" 2>console_bad2.err; r=$?; test $r -eq 2 && grep -q 'obstacles\\[2\\].circle.radius: expected a number in' console_bad2.err"
    $<TARGET_FILE:needlesteer> ${CMAKE_CURRENT_SOURCE_DIR}/resources/scenarios/bad-negative-radius.json)
set_tests_properties(cli/console_bad_files_exit_2 PROPERTIES LABELS cli TIMEOUT 60)

# `needlesteer review` without a display: says that it needs one (or the offscreen platform
# with --screenshot) and exits 2, before Qt could abort the process; with the offscreen
# platform and no --screenshot there would be no window to show: exit 2 as well.
add_test(NAME cli/review_without_display_exits_2 COMMAND sh -c
    "rm -rf review_headless && \"$0\" simulate \"$1\" --feedback none --record review_headless >/dev/null && s=$(ls review_headless/*.nsession.sqlite) && env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM \"$0\" review \"$s\" 2>review_headless.err; r=$?; test $r -eq 2 && grep -q 'no display: review needs one' review_headless.err && QT_QPA_PLATFORM=offscreen \"$0\" review \"$s\" 2>review_offscreen.err; r=$?; test $r -eq 2 && grep -q 'shows no window; expected --screenshot' review_offscreen.err && env -u QT_QPA_PLATFORM DISPLAY=:97 \"$0\" review \"$s\" 2>review_nox.err; r=$?; test $r -eq 2 && grep -q 'no X server on DISPLAY=:97' review_nox.err"
    $<TARGET_FILE:needlesteer> ${PROJECT_SOURCE_DIR}/resources/scenarios/paper-single-arc.json)
set_tests_properties(cli/review_without_display_exits_2 PROPERTIES LABELS cli TIMEOUT 120)

# `needlesteer simulate --realtime --record` killed mid-run: SIGKILL leaves a readable session,
# "interrupted", with the telemetry committed up to its last batch; SIGTERM (and Ctrl+C) ends
# the run as the operator's Stop, holds the needle, closes the session ("complete", its reason
# "stopped: interrupted") and exits 143 naming the signal.
add_test(NAME cli/simulate_realtime_record_killed COMMAND sh -c
    "for d in killed_kill killed_term; do rm -rf $d; done; \"$0\" simulate \"$1\" --feedback tracking --realtime --record killed_kill >/dev/null 2>&1 & p=$!; i=0; until ls killed_kill/*.nsession.sqlite >/dev/null 2>&1 || test $i -ge 300; do sleep 0.1; i=$((i+1)); done; sleep 3; kill -KILL $p; wait $p; test $? -eq 137 || exit 11; \"$0\" sessions killed_kill --json >killed_kill.json || exit 12; grep -q '\"state\":\"interrupted\"' killed_kill.json || exit 13; n=$(sed 's/.*\"telemetry_samples\":\\([0-9]*\\).*/\\1/' killed_kill.json); test $n -gt 1000 || exit 14; \"$0\" simulate \"$1\" --feedback tracking --realtime --record killed_term --runs 2 >killed_term.out 2>killed_term.err & p=$!; i=0; until ls killed_term/*.nsession.sqlite >/dev/null 2>&1 || test $i -ge 300; do sleep 0.1; i=$((i+1)); done; sleep 2; kill -TERM $p; wait $p; test $? -eq 143 || exit 15; grep -q 'interrupted by SIGTERM: 0 of 2 run(s) finished, 1 stopped mid-insertion' killed_term.err || exit 16; grep -q 'end stopped: interrupted' killed_term.out || exit 17; \"$0\" sessions killed_term --json >killed_term.json || exit 18; test $(wc -l <killed_term.json) -eq 1 && grep -q '\"state\":\"complete\"' killed_term.json || exit 19"
    $<TARGET_FILE:needlesteer> ${PROJECT_SOURCE_DIR}/resources/scenarios/paper-single-arc.json)
set_tests_properties(cli/simulate_realtime_record_killed PROPERTIES LABELS cli TIMEOUT 120)

# `needlesteer soak`: a short soak through the real executable, every example and
# feedback mode with a random fault each; it exits 1 on any run that moved while held, did not
# zero its commands within a cycle, or left a fault out of its session. docs/safety.md "Soak"
# has the 10-minute run.
add_test(NAME cli/soak_short COMMAND needlesteer soak
    ${PROJECT_SOURCE_DIR}/resources/scenarios/paper-single-arc.json
    ${PROJECT_SOURCE_DIR}/resources/scenarios/obstacle-detour.json
    ${PROJECT_SOURCE_DIR}/resources/scenarios/moving-target.json
    ${PROJECT_SOURCE_DIR}/resources/scenarios/narrow-gap.json
    --runs 12 --minutes 5 --jobs 2 --seed 100 --record soak_short_sessions)
set_tests_properties(cli/soak_short PROPERTIES LABELS cli TIMEOUT 600
    PASS_REGULAR_EXPRESSION "\"runs\": 12,[^}]*")

# The robot plugin template builds on its own, as a lab builds it (examples/robot-plugin/).
add_test(NAME packaging/robot_plugin_template_builds_alone COMMAND sh -c
    "rm -rf template_build && \"$0\" -S \"$1\" -B template_build -DNEEDLESTEER_SOURCE_DIR=\"$2\" >/dev/null && \"$0\" --build template_build && test -f template_build/libmy_arm_plugin.so"
    ${CMAKE_COMMAND} ${PROJECT_SOURCE_DIR}/examples/robot-plugin ${PROJECT_SOURCE_DIR})
set_tests_properties(packaging/robot_plugin_template_builds_alone PROPERTIES LABELS packaging
    TIMEOUT 300)

# Builds the .deb and checks its control file and file list (tests/packaging/check_deb.sh).
add_test(NAME packaging/deb
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/packaging/check_deb.sh" "${PROJECT_BINARY_DIR}")
set_tests_properties(packaging/deb PROPERTIES LABELS packaging TIMEOUT 900 RUN_SERIAL TRUE)

# `cmake --build --preset asan` builds only what the asan test run needs.
get_property(unit_tests GLOBAL PROPERTY NEEDLESTEER_TESTS_unit)
add_custom_target(unit_tests DEPENDS ${unit_tests})
# `cmake --build --preset tsan` builds only the threaded tests the tsan run takes: the control
# loop and its channels, the steering loop, the link, the recorder and the controller process.
# The console's threads (planner worker, camera pipeline) talk through Qt's queued
# connections, whose futex-based QMutex ThreadSanitizer cannot see in Debian's
# uninstrumented Qt; docs/safety.md "Sanitizers" says how they are covered instead.
add_custom_target(threaded_tests DEPENDS
    test_hw_rt test_hw_robot test_hw_simulated test_hw_link test_hw_recording test_app_controller)
