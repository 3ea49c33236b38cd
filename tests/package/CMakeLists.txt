# Both ways a user consumes pointmass: find_package after install, and add_subdirectory.
# Each test configures and builds tests/package/consumer, the README's snippet, from scratch,
# with this build's compiler (preset clang runs them with clang++).
set(consumer ${CMAKE_CURRENT_SOURCE_DIR}/consumer)
set(work ${CMAKE_CURRENT_BINARY_DIR})

add_test(NAME package.install
         COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${work}/prefix)
add_test(NAME package.find_package
         COMMAND ${CMAKE_COMMAND} -E env CMAKE_PREFIX_PATH=${work}/prefix
                 ${CMAKE_CTEST_COMMAND} --build-and-test ${consumer} ${work}/find_package
                 --build-generator ${CMAKE_GENERATOR} --build-options -DPOINTMASS_CONSUME=find_package
                 -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                 --test-command consumer)
add_test(NAME package.add_subdirectory
         COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${consumer} ${work}/add_subdirectory
                 --build-generator ${CMAKE_GENERATOR}
                 --build-options -DPOINTMASS_CONSUME=add_subdirectory
                 -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} -DPOINTMASS_SOURCE=${PROJECT_SOURCE_DIR}
                 --test-command consumer)
set_tests_properties(package.install PROPERTIES FIXTURES_SETUP pointmass_installed)
set_tests_properties(package.find_package PROPERTIES FIXTURES_REQUIRED pointmass_installed)
# Each compiles the set header-only (about 30 s): started first, so that they do not end last.
set_tests_properties(package.install package.find_package package.add_subdirectory
                     PROPERTIES COST 1000)
