# haptic_firmware: the armband's plain-C core (pattern engine, protocol, armband logic) as a
# host library for unit tests and the driver, and the ATmega328P firmware ELF built with avr-gcc
# (flash/RAM use printed by avr-size at build time).
cmake_minimum_required(VERSION 3.16)
project(haptic_firmware VERSION 1.0.0 LANGUAGES C)
set(CMAKE_C_STANDARD 99)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

set(COMMON_SOURCES common/pattern_engine.c common/protocol.c common/armband.c)
add_library(haptic_common STATIC ${COMMON_SOURCES})
target_include_directories(haptic_common PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/common>" "$<INSTALL_INTERFACE:include/haptic_firmware>")
target_compile_options(haptic_common PRIVATE -Wall -Wextra)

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
  target_compile_options(haptic_sim PRIVATE -Wall -Wno-unused-parameter)
  install(TARGETS haptic_sim EXPORT haptic_firmwareTargets RUNTIME DESTINATION bin)
else()
  message(WARNING "libsimavr or libelf not found: haptic_sim is not built (launch_scripts/setup.sh installs them)")
endif()

include(GNUInstallDirs)
install(TARGETS haptic_common EXPORT haptic_firmwareTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES common/pattern_engine.h common/protocol.h common/armband.h DESTINATION include/haptic_firmware)
install(EXPORT haptic_firmwareTargets NAMESPACE haptic_firmware:: DESTINATION share/haptic_firmware/cmake)
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/haptic_firmwareConfig.cmake"
  "include(\"\${CMAKE_CURRENT_LIST_DIR}/haptic_firmwareTargets.cmake\")\nset(HAPTIC_FIRMWARE_ELF \"${CMAKE_INSTALL_PREFIX}/share/haptic_firmware/haptic_armband.elf\")\n")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/haptic_firmwareConfig.cmake" DESTINATION share/haptic_firmware/cmake)
