/* Vibration patterns of the haptic armband (thesis section VI, appendix A.3), as a
 * non-blocking state machine: the firmware calls pe_update() every few milliseconds and keeps
 * reading its serial port in between (the thesis's sketch blocked for a whole second).
 * Plain C99, no hardware: shared by the ATmega328P firmware and the host unit tests. */
#ifndef HAPTIC_PATTERN_ENGINE_H
#define HAPTIC_PATTERN_ENGINE_H

#include <stdbool.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define PE_MOTORS 4

enum pe_pattern {
  PE_PATTERN_STOP = 0,  /* all motors off */
  PE_PATTERN_PULSE = 1, /* thesis pattern 1: all motors 150 ms on / 50 ms off, five times (1 s) */
  PE_PATTERN_WAVE = 2,  /* thesis pattern 2: a sine bump travelling around the arm in 1 s */
  PE_PATTERN_COUNT
};

/* Pattern timing, milliseconds. */
#define PE_PULSE_ON_MS 150u
#define PE_PULSE_OFF_MS 50u
#define PE_PULSE_REPEATS 5u
#define PE_WAVE_MS 1000u
#define PE_WAVE_WIDTH_MS 333u /* each motor's half-sine lasts a third of the wave ... */
#define PE_WAVE_STEP_MS 222u  /* ... and starts 222 ms after the previous one (0, 222, 444, 666) */

/* A fleet's cue names its UAV before the pattern: UAV K (1..PE_IDENTITY_MAX) is K taps of all
 * motors, then a pause, then the pattern (identity 0: the pattern alone, as for one UAV). Eight
 * taps, the pause and a 1 s pattern take 2.9 s, within the 3 s between a help request's cues. */
#define PE_IDENTITY_MAX 8u
#define PE_TAP_ON_MS 80u
#define PE_TAP_OFF_MS 120u
#define PE_TAP_PAUSE_MS 300u /* after the last tap's off time, before the pattern */

typedef struct {
  uint8_t pattern;
  uint8_t intensity; /* peak duty 0..255 */
  uint8_t identity;  /* taps before the pattern (0: none) */
  uint32_t start_ms;
  bool active;
} pe_state;

void pe_init(pe_state* s);
/* Starts a pattern now; returns false (and changes nothing) for an unknown pattern. */
bool pe_start(pe_state* s, uint8_t pattern, uint8_t intensity, uint32_t now_ms);
/* The same with the UAV's identity taps first; false (nothing changed) for an identity above
 * PE_IDENTITY_MAX. */
bool pe_start_identified(pe_state* s, uint8_t pattern, uint8_t intensity, uint8_t identity, uint32_t now_ms);
void pe_stop(pe_state* s);
/* Duties of the four motors at now_ms; returns whether a pattern is still playing. */
bool pe_update(pe_state* s, uint32_t now_ms, uint8_t duty[PE_MOTORS]);
/* Length of a pattern in ms (0 for stop or unknown). */
uint32_t pe_duration_ms(uint8_t pattern);
/* Length of the identity taps and pause before a pattern (0 for identity 0). */
uint32_t pe_identity_ms(uint8_t identity);

#ifdef __cplusplus
}
#endif
#endif
