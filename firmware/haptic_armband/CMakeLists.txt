# haptic_firmware: the armband's plain-C core (pattern engine, protocol, armband logic) as a
# host library for unit tests and the driver, and the ATmega328P firmware ELF built with avr-gcc
# (flash/RAM use printed by avr-size at build time).
cmake_minimum_required(VERSION 3.16)
project(haptic_firmware VERSION 1.0.0 LANGUAGES C CXX)
find_package(bilateral_cmake REQUIRED)
bilateral_conventions()
set(CMAKE_C_STANDARD 99)

set(COMMON_SOURCES common/pattern_engine.c common/protocol.c common/armband.c)
add_library(haptic_common STATIC ${COMMON_SOURCES})
target_include_directories(haptic_common PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/common>" "$<INSTALL_INTERFACE:include/haptic_firmware>")

find_program(AVR_GCC avr-gcc)
find_program(AVR_SIZE avr-size)
find_program(AVR_OBJCOPY avr-objcopy)
set(FIRMWARE_ELF "${CMAKE_CURRENT_BINARY_DIR}/haptic_armband.elf")
if(AVR_GCC AND AVR_SIZE AND AVR_OBJCOPY)
  set(AVR_SOURCES avr/main.c ${COMMON_SOURCES})
  list(TRANSFORM AVR_SOURCES PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/")
  add_custom_command(OUTPUT "${FIRMWARE_ELF}" "${CMAKE_CURRENT_BINARY_DIR}/haptic_armband.hex"
    COMMAND ${AVR_GCC} -mmcu=atmega328p -DF_CPU=16000000UL -Os -std=gnu99 -Wall -Wextra
            -ffunction-sections -fdata-sections -Wl,--gc-sections
            -I "${CMAKE_CURRENT_SOURCE_DIR}/common" ${AVR_SOURCES} -o "${FIRMWARE_ELF}"
    COMMAND ${AVR_OBJCOPY} -O ihex -R .eeprom "${FIRMWARE_ELF}" "${CMAKE_CURRENT_BINARY_DIR}/haptic_armband.hex"
    COMMAND ${AVR_SIZE} --format=avr --mcu=atmega328p "${FIRMWARE_ELF}"
    DEPENDS ${AVR_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/common/pattern_engine.h
            ${CMAKE_CURRENT_SOURCE_DIR}/common/protocol.h ${CMAKE_CURRENT_SOURCE_DIR}/common/armband.h
    COMMENT "avr-gcc: haptic_armband.elf for the ATmega328P"
    VERBATIM)
  add_custom_target(haptic_armband_elf ALL DEPENDS "${FIRMWARE_ELF}")
  install(FILES "${FIRMWARE_ELF}" "${CMAKE_CURRENT_BINARY_DIR}/haptic_armband.hex" DESTINATION share/haptic_firmware)
else()
  message(WARNING "avr-gcc/avr-size/avr-objcopy not found: the firmware ELF is not built (launch_scripts/setup.sh installs gcc-avr)")
endif()

# The simulation harness (libsimavr): runs the ELF, UART0 on a pty, motor pins traced.
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(SIMAVR IMPORTED_TARGET simavr)
endif()
find_library(ELF_LIB elf)
if(SIMAVR_FOUND AND ELF_LIB)
  add_executable(haptic_sim sim/haptic_sim.c)
  target_link_libraries(haptic_sim PRIVATE PkgConfig::SIMAVR ${ELF_LIB} util)
  target_compile_options(haptic_sim PRIVATE -Wno-unused-parameter)  # simavr's headers
  set(HAPTIC_SIM haptic_sim)
else()
  message(WARNING "libsimavr or libelf not found: haptic_sim is not built (launch_scripts/setup.sh installs them)")
endif()

install(FILES common/pattern_engine.h common/protocol.h common/armband.h DESTINATION include/haptic_firmware)
bilateral_install_package(TARGETS haptic_common ${HAPTIC_SIM}
  EXTRA_CONFIG "set(HAPTIC_FIRMWARE_ELF \"\${PACKAGE_PREFIX_DIR}/share/haptic_firmware/haptic_armband.elf\")")

if(BUILD_TESTING)
  bilateral_add_gtest(test_armband SOURCES test/test_armband.cpp LIBS haptic_common)
endif()
