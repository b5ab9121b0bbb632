#include "pattern_engine.h"

/* sin(pi * k / 32) * 255 for k = 0..32: a half sine without floating point. */
static const uint8_t kHalfSine[33] = {0,   25,  50,  74,  98,  120, 142, 162, 180, 197, 212,
                                      225, 236, 244, 250, 254, 255, 254, 250, 244, 236, 225,
                                      212, 197, 180, 162, 142, 120, 98,  74,  50,  25,  0};

void pe_init(pe_state* s) {
  s->pattern = PE_PATTERN_STOP;
  s->intensity = 0;
  s->identity = 0;
  s->start_ms = 0;
  s->active = false;
}

uint32_t pe_duration_ms(uint8_t pattern) {
  switch (pattern) {
    case PE_PATTERN_PULSE:
      return PE_PULSE_REPEATS * (PE_PULSE_ON_MS + PE_PULSE_OFF_MS);
    case PE_PATTERN_WAVE:
      return PE_WAVE_MS;
    default:
      return 0;
  }
}

uint32_t pe_identity_ms(uint8_t identity) {
  return identity ? (uint32_t)identity * (PE_TAP_ON_MS + PE_TAP_OFF_MS) + PE_TAP_PAUSE_MS : 0u;
}

bool pe_start(pe_state* s, uint8_t pattern, uint8_t intensity, uint32_t now_ms) {
  return pe_start_identified(s, pattern, intensity, 0, now_ms);
}

bool pe_start_identified(pe_state* s, uint8_t pattern, uint8_t intensity, uint8_t identity, uint32_t now_ms) {
  if (pattern >= PE_PATTERN_COUNT || identity > PE_IDENTITY_MAX) return false;
  if (pattern == PE_PATTERN_STOP) {
    pe_stop(s);
    return true;
  }
  s->pattern = pattern;
  s->intensity = intensity;
  s->identity = identity;
  s->start_ms = now_ms;
  s->active = true;
  return true;
}

void pe_stop(pe_state* s) {
  s->active = false;
  s->pattern = PE_PATTERN_STOP;
}

static uint8_t scale(uint8_t v, uint8_t intensity) { return (uint8_t)(((uint16_t)v * intensity + 127) / 255); }

bool pe_update(pe_state* s, uint32_t now_ms, uint8_t duty[PE_MOTORS]) {
  uint8_t k;
  for (k = 0; k < PE_MOTORS; ++k) duty[k] = 0;
  if (!s->active) return false;
  uint32_t t = now_ms - s->start_ms; /* wraps correctly with unsigned arithmetic */
  const uint32_t taps = pe_identity_ms(s->identity);
  if (t >= taps + pe_duration_ms(s->pattern)) {
    pe_stop(s);
    return false;
  }
  if (t < taps) { /* the identity: K taps of all motors, then the pause */
    if (t < (uint32_t)s->identity * (PE_TAP_ON_MS + PE_TAP_OFF_MS) && t % (PE_TAP_ON_MS + PE_TAP_OFF_MS) < PE_TAP_ON_MS)
      for (k = 0; k < PE_MOTORS; ++k) duty[k] = s->intensity;
    return true;
  }
  t -= taps;
  if (s->pattern == PE_PATTERN_PULSE) {
    const uint32_t phase = t % (PE_PULSE_ON_MS + PE_PULSE_OFF_MS);
    if (phase < PE_PULSE_ON_MS)
      for (k = 0; k < PE_MOTORS; ++k) duty[k] = s->intensity;
  } else if (s->pattern == PE_PATTERN_WAVE) {
    for (k = 0; k < PE_MOTORS; ++k) {
      const uint32_t begin = (uint32_t)k * PE_WAVE_STEP_MS;
      if (t >= begin && t < begin + PE_WAVE_WIDTH_MS) {
        const uint32_t i = (t - begin) * 32u / PE_WAVE_WIDTH_MS;
        duty[k] = scale(kHalfSine[i], s->intensity);
      }
    }
  }
  return true;
}
