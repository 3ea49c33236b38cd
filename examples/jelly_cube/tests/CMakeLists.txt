# Tests of the jelly_cube program: its physics, its pictures and its command line.
find_package(GTest REQUIRED)
find_package(PNG REQUIRED)
include(GoogleTest)

# OSMesa keeps a few hundred bytes per context; the renderer's suppressions name only Mesa's and
# LLVM's libraries, so a leak of ours still fails a sanitizer build.
set(jelly_cube_test_env "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/examples/render/lsan.supp")

add_executable(jelly_cube_physics_test physics_test.cpp)
target_link_libraries(jelly_cube_physics_test PRIVATE jelly_cube_core GTest::gtest_main)
pointmass_strict_warnings(jelly_cube_physics_test)
gtest_discover_tests(jelly_cube_physics_test PROPERTIES ENVIRONMENT "${jelly_cube_test_env}"
                     DISCOVERY_MODE PRE_TEST)

add_executable(jelly_cube_image_test image_test.cpp)
target_link_libraries(jelly_cube_image_test PRIVATE jelly_cube_core PNG::PNG GTest::gtest_main)
pointmass_strict_warnings(jelly_cube_image_test)
gtest_discover_tests(jelly_cube_image_test PROPERTIES ENVIRONMENT "${jelly_cube_test_env}"
                     DISCOVERY_MODE PRE_TEST)

# The binary itself with bad options: a non-zero exit, a message naming the problem, no file.
# Each case: name, expected text of the message, arguments separated by '|'.
function(jelly_cube_rejects name expect args)
  add_test(NAME jelly_cube.rejects.${name}
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:jelly_cube> "-DARGS=${args}"
                   "-DEXPECT=${expect}" -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/rejects/${name}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
  set_tests_properties(jelly_cube.rejects.${name} PROPERTIES ENVIRONMENT "${jelly_cube_test_env}")
endfunction()
jelly_cube_rejects(unknown_algorithm "algorithm" "--algorithm|rk4")
jelly_cube_rejects(too_few_points "points" "--points|1")
jelly_cube_rejects(negative_dt "dt" "--dt|-0.001")
jelly_cube_rejects(dt_above_limit "stability limit" "--dt|0.01")
jelly_cube_rejects(undamped_euler "Euler" "-a|euler|--zeta|0")
jelly_cube_rejects(zero_width "width" "--width|0")
jelly_cube_rejects(picture_after_end "--at" "--at|9|--time|5")
jelly_cube_rejects(missing_directory "does not exist" "-o|no/such/dir/cube.png")
jelly_cube_rejects(unknown_option "bogus" "--bogus")
jelly_cube_rejects(one_frame "frames" "--frames|1")
jelly_cube_rejects(unknown_camera "camera" "--camera|fisheye")
jelly_cube_rejects(blown_up "blew up" "-a|euler|--zeta|0.05|--dt|0.004|--allow-unstable|-W|64|-H|36")
jelly_cube_rejects(blown_up_sequence "blew up"
                   "--frames|5|-a|euler|--zeta|0.05|--dt|0.004|--allow-unstable|-W|64|-H|36|--no-video")

# Numbers that are not finite, refused by the option that names them, with the value, before
# anything is simulated (exit 2, nothing on stdout). CLI11 reads "nan", "inf" and "1e999" as
# numbers and its ranges let NaN through.
function(jelly_cube_refuses_up_front name expect args)
  add_test(NAME jelly_cube.rejects.${name}
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:jelly_cube> "-DARGS=${args}"
                   "-DEXPECT=${expect}" -DSTATUS=2 -DQUIET=ON
                   -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/rejects/${name}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
  set_tests_properties(jelly_cube.rejects.${name} PROPERTIES ENVIRONMENT "${jelly_cube_test_env}")
endfunction()
jelly_cube_refuses_up_front(at_nan "--at: nan is not a finite number" "--at|nan|-W|64|-H|36")
jelly_cube_refuses_up_front(azimuth_nan "--azimuth: nan is not a finite number"
                            "--azimuth|nan|-W|64|-H|36|--time|0.2")
jelly_cube_refuses_up_front(elevation_nan "--elevation: -nan is not a finite number"
                            "--elevation|-nan|-W|64|-H|36|--time|0.2")
jelly_cube_refuses_up_front(dt_nan "--dt: NaN is not a finite number" "--dt|NaN|-W|64|-H|36")
jelly_cube_refuses_up_front(stiffness_inf "--stiffness: inf is not a finite number" "-k|inf")
jelly_cube_refuses_up_front(zeta_nan "--zeta: nan is not a finite number" "--zeta|nan")
jelly_cube_refuses_up_front(time_overflow "--time: 1e999 is not a finite number" "-t|1e999")
jelly_cube_refuses_up_front(strain_scale_nan "--strain-scale: nan is not a finite number"
                            "--strain-scale|nan|-W|64|-H|36|--time|0.2")
# A negative count once wrapped to 2^64 - 1 and was reported as "points = 18446744073709551615".
jelly_cube_refuses_up_front(points_negative "--points: -1 must be >= 0" "-n|-1")
