/* The armband's behaviour, independent of the chip: frames in -> replies out and motor duties,
 * with the watchdog. The AVR main loop and the host tests drive the same code. */
#ifndef HAPTIC_ARMBAND_H
#define HAPTIC_ARMBAND_H

#include "pattern_engine.h"
#include "protocol.h"

#ifdef __cplusplus
extern "C" {
#endif

#define ARMBAND_FW_MAJOR 1
#define ARMBAND_FW_MINOR 1

typedef void (*armband_send_fn)(const uint8_t* bytes, size_t n, void* user);

typedef struct {
  proto_parser parser;
  pe_state engine;
  uint32_t last_frame_ms;
  bool host_alive;
  uint32_t frames, errors;
  armband_send_fn send;
  void* user;
} armband;

void armband_init(armband* a, armband_send_fn send, void* user, uint32_t now_ms);
/* A received byte. */
void armband_rx(armband* a, uint8_t byte, uint32_t now_ms);
/* Periodic work (every few ms): truncated frames, the watchdog, the pattern; writes the duties. */
void armband_tick(armband* a, uint32_t now_ms, uint8_t duty[PE_MOTORS]);

#ifdef __cplusplus
}
#endif
#endif
