cmake_minimum_required(VERSION 3.20)
project(tribodyn VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

# scikit-build-core sets SKBUILD=2, which option() would read as OFF: test DEFINED instead.
if(DEFINED SKBUILD)
  set(_tribodyn_default_python ON)
  set(_tribodyn_default_native OFF)
  set(_tribodyn_app_destination ${SKBUILD_SCRIPTS_DIR})  # the wheel installs it beside `tribodyn`
else()
  set(_tribodyn_default_python OFF)
  set(_tribodyn_default_native ON)
  set(_tribodyn_app_destination bin)
endif()
option(TRIBODYN_BUILD_PYTHON "Build the tribodyn._core extension module" ${_tribodyn_default_python})
option(TRIBODYN_BUILD_TESTS "Build the GoogleTest suite (CTest)" ${_tribodyn_default_native})
option(TRIBODYN_BUILD_APP "Build the standalone tribodyn-run executable" ON)
# AddressSanitizer + UndefinedBehaviorSanitizer on everything built here (scripts/sanitize.sh): memory errors,
# leaks (SUNDIALS' allocations included: they are freed by our RAII wrappers) and UB abort the test.
option(TRIBODYN_SANITIZE "Build with -fsanitize=address,undefined (debug aid; slow)" OFF)
if(TRIBODYN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUNDIALS REQUIRED)
find_package(tomlplusplus REQUIRED)
# FFTW3 (Debian libfftw3-dev) for the EHL DC-FFT deformation; its threads library for SolverOptions::threads.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_library(FFTW3_THREADS_LIBRARY NAMES fftw3_threads HINTS ${FFTW3_LIBRARY_DIRS} REQUIRED)
find_package(Threads REQUIRED)

# One library holds every area; each area is a folder of sources (cpp/src/<area>/*.cpp).
file(GLOB_RECURSE TRIBODYN_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cpp/src/*.cpp)
add_library(tribodyn STATIC ${TRIBODYN_SOURCES})
target_include_directories(tribodyn PUBLIC ${PROJECT_SOURCE_DIR}/cpp/include)
target_link_libraries(tribodyn PUBLIC Eigen3::Eigen SUNDIALS::cvode SUNDIALS::nvecserial
  SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense SUNDIALS::sunnonlinsolfixedpoint tomlplusplus::tomlplusplus
  ${FFTW3_THREADS_LIBRARY} PkgConfig::FFTW3 Threads::Threads)
target_compile_definitions(tribodyn PUBLIC TRIBODYN_VERSION="${PROJECT_VERSION}")
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  # Aggregates with default member initializers are used on purpose (KeySpec rows, option structs).
  target_compile_options(tribodyn PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
endif()

if(TRIBODYN_BUILD_APP)
  find_package(netCDF REQUIRED)
  file(GLOB TRIBODYN_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cpp/app/*.cpp)
  add_executable(tribodyn-run ${TRIBODYN_APP_SOURCES})
  target_link_libraries(tribodyn-run PRIVATE tribodyn netCDF::netcdf)
  install(TARGETS tribodyn-run RUNTIME DESTINATION ${_tribodyn_app_destination})
endif()

if(TRIBODYN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB TRIBODYN_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/cpp/*.cpp)
  add_executable(tribodyn_tests ${TRIBODYN_TEST_SOURCES})
  target_link_libraries(tribodyn_tests PRIVATE tribodyn GTest::gtest GTest::gtest_main)
  target_compile_definitions(tribodyn_tests PRIVATE
    TRIBODYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  include(GoogleTest)
  gtest_discover_tests(tribodyn_tests DISCOVERY_TIMEOUT 60)
  if(TRIBODYN_BUILD_APP)
    add_test(NAME app_runs_shipped_case
      COMMAND tribodyn-run ${PROJECT_SOURCE_DIR}/tests/data/planetary_short.toml
              -o ${CMAKE_BINARY_DIR}/app_planetary_short.nc)
    add_test(NAME app_runs_ehl_case
      COMMAND tribodyn-run ${PROJECT_SOURCE_DIR}/cases/ehl_ball_on_disc.toml
              -o ${CMAKE_BINARY_DIR}/app_ehl_ball_on_disc.nc)
    add_test(NAME app_validates_hypoid_case
      COMMAND tribodyn-run ${PROJECT_SOURCE_DIR}/cases/hypoid_complete.toml --validate)
    add_test(NAME app_validates_double_helical_data
      COMMAND tribodyn-run ${PROJECT_SOURCE_DIR}/cases/data/double_helical_planetary.toml --validate)
  endif()
endif()

if(TRIBODYN_BUILD_PYTHON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  # Debian's pybind11 2.10 corrupts NumPy 2 arrays: require the PyPI one.
  find_package(pybind11 2.12 CONFIG REQUIRED)
  file(GLOB TRIBODYN_BINDING_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cpp/bindings/*.cpp)
  pybind11_add_module(_core ${TRIBODYN_BINDING_SOURCES})
  target_link_libraries(_core PRIVATE tribodyn)
  install(TARGETS _core DESTINATION tribodyn)
endif()
