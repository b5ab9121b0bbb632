# bilateral_protocols: the devices' wire protocols (Myo streamer, AR.Drone AT/navdata, XSens
# MVN, OptiTrack NatNet) as pure codecs, plus a small UDP socket. No DDS: the drivers and the
# simulated operator (which can wear emulated devices) both build on it. Its tests: byte-exact
# codec tests, the sequence filter, and libFuzzer targets of every parser.
cmake_minimum_required(VERSION 3.16)
project(bilateral_protocols VERSION 0.2.0 LANGUAGES CXX)
find_package(bilateral_cmake REQUIRED)
bilateral_conventions()

set(CODECS myo_streamer ardrone mvn natnet)
set(SOURCES src/udp.cpp src/ardrone_flight.cpp src/device_faults.cpp)
foreach(c ${CODECS})
  list(APPEND SOURCES src/${c}.cpp)
endforeach()
add_library(bilateral_protocols SHARED ${SOURCES})
target_include_directories(bilateral_protocols PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:include>")

install(DIRECTORY include/ DESTINATION include)
bilateral_install_package(TARGETS bilateral_protocols)

if(BUILD_TESTING)
  bilateral_add_gtest(test_ardrone_protocol SOURCES test/test_ardrone_protocol.cpp LIBS bilateral_protocols)
  bilateral_add_gtest(test_sequence_filter SOURCES test/test_sequence_filter.cpp LIBS bilateral_protocols)
  bilateral_add_gtest(test_ardrone_flight SOURCES test/test_ardrone_flight.cpp LIBS bilateral_protocols)
  bilateral_add_gtest(test_device_faults SOURCES test/test_device_faults.cpp LIBS bilateral_protocols)

  # libFuzzer (clang): the parsers need coverage instrumentation, so the codecs are built a
  # second time by clang into a fuzzing variant of this library (libbilateral_protocols_fuzz.a,
  # -fsanitize=fuzzer-no-link,address,undefined), which each harness links. Each target runs a
  # bounded number of iterations in the test suite; run longer by hand, e.g.
  #   build/bilateral_protocols/fuzz_myo_reply -max_total_time=600
  find_program(CLANGXX clang++)
  find_program(LLVM_AR NAMES llvm-ar-14 llvm-ar ar)
  if(CLANGXX)
    set(fuzz_flags -std=c++17 -O1 -g -fsanitize=fuzzer-no-link,address,undefined
      -I "${CMAKE_CURRENT_SOURCE_DIR}/include")
    set(fuzz_objects)
    foreach(c ${CODECS})
      set(obj "${CMAKE_CURRENT_BINARY_DIR}/fuzz_lib/${c}.o")
      add_custom_command(OUTPUT "${obj}"
        COMMAND ${CMAKE_COMMAND} -E make_directory "${CMAKE_CURRENT_BINARY_DIR}/fuzz_lib"
        COMMAND ${CLANGXX} ${fuzz_flags} -c "${CMAKE_CURRENT_SOURCE_DIR}/src/${c}.cpp" -o "${obj}"
        DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/${c}.cpp" COMMENT "clang (fuzzing variant): ${c}" VERBATIM)
      list(APPEND fuzz_objects "${obj}")
    endforeach()
    set(fuzz_lib "${CMAKE_CURRENT_BINARY_DIR}/libbilateral_protocols_fuzz.a")
    add_custom_command(OUTPUT "${fuzz_lib}" COMMAND ${LLVM_AR} rcs "${fuzz_lib}" ${fuzz_objects}
      DEPENDS ${fuzz_objects} COMMENT "libbilateral_protocols_fuzz.a" VERBATIM)
    set(fuzz_bins)
    foreach(name fuzz_myo_reply fuzz_navdata fuzz_mvn fuzz_natnet)
      set(bin "${CMAKE_CURRENT_BINARY_DIR}/${name}")
      add_custom_command(OUTPUT "${bin}"
        COMMAND ${CLANGXX} ${fuzz_flags} -fsanitize=fuzzer "${CMAKE_CURRENT_SOURCE_DIR}/test/fuzz/${name}.cpp"
                "${fuzz_lib}" -o "${bin}"
        DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test/fuzz/${name}.cpp" "${fuzz_lib}" COMMENT "libFuzzer: ${name}" VERBATIM)
      list(APPEND fuzz_bins "${bin}")
      add_test(NAME ${name} COMMAND "${bin}" -runs=200000 -max_len=512)
      set_tests_properties(${name} PROPERTIES TIMEOUT 300 LABELS "${PROJECT_NAME};fuzz")
    endforeach()
    add_custom_target(fuzz_targets ALL DEPENDS ${fuzz_bins})
  else()
    message(WARNING "clang++ not found: the fuzz targets are not built (launch_scripts/setup.sh installs clang)")
  endif()
endif()
