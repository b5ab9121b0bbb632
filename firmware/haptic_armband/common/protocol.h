/* The armband's framed serial protocol (host <-> Arduino), plain C99, shared by the firmware,
 * the host driver and the unit tests.
 *
 *   frame := 0x7E LEN CMD PAYLOAD[LEN-1] CRC8
 *   LEN   := number of bytes of CMD + PAYLOAD, 1..PROTO_MAX_LEN
 *   CRC8  := CRC-8 (polynomial 0x07, init 0x00) over LEN, CMD and PAYLOAD
 *
 * Host -> armband                          Armband -> host
 *   HELLO   0x01 [host_version]              VERSION 0x81 [proto_version fw_major fw_minor]
 *   START   0x02 [seq pattern intensity      ACK     0x82/0x83/0x84 [seq]  (0x80 | command)
 *                 (identity)]
 *   STOP    0x03 [seq]                       NACK    0xE0 [error command]
 *   PING    0x04 [seq]  (keep-alive)         DONE    0xD0 [pattern]  (a pattern finished)
 * Any valid frame feeds the watchdog: motors stop when the host is silent for
 * PROTO_WATCHDOG_MS. START's identity (version 2; optional, 0 when absent) is the UAV of a fleet
 * the cue is for, 1..PE_IDENTITY_MAX: played as that many taps before the pattern. A frame not completed within
 * PROTO_BYTE_TIMEOUT_MS of its start byte is a truncated frame: dropped with NACK(PROTO_ERR_TRUNCATED). */
#ifndef HAPTIC_PROTOCOL_H
#define HAPTIC_PROTOCOL_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define PROTO_START 0x7E
#define PROTO_VERSION 2 /* 2: START may carry the UAV identity */
#define PROTO_MAX_LEN 16
#define PROTO_BYTE_TIMEOUT_MS 50u
#define PROTO_WATCHDOG_MS 500u /* the host pings every 200 ms while it lives */

enum proto_cmd {
  PROTO_HELLO = 0x01,
  PROTO_START_PATTERN = 0x02,
  PROTO_STOP = 0x03,
  PROTO_PING = 0x04,
  PROTO_VERSION_REPLY = 0x81,
  PROTO_ACK_MASK = 0x80,
  PROTO_DONE = 0xD0,
  PROTO_NACK = 0xE0,
};

enum proto_error {
  PROTO_ERR_NONE = 0,
  PROTO_ERR_CHECKSUM = 1,
  PROTO_ERR_UNKNOWN_COMMAND = 2,
  PROTO_ERR_LENGTH = 3,
  PROTO_ERR_TRUNCATED = 4,
  PROTO_ERR_ARGUMENT = 5,
};

typedef struct {
  uint8_t cmd;
  uint8_t len; /* payload bytes */
  uint8_t payload[PROTO_MAX_LEN - 1];
} proto_frame;

typedef enum { PROTO_NEED_MORE = 0, PROTO_GOT_FRAME = 1, PROTO_GOT_ERROR = 2 } proto_result;

typedef struct {
  uint8_t state; /* 0 idle, 1 length, 2 body, 3 crc */
  uint8_t len, pos;
  uint8_t body[PROTO_MAX_LEN];
  uint32_t start_ms;
  uint8_t error;
} proto_parser;

uint8_t proto_crc8(const uint8_t* data, size_t n);
void proto_parser_init(proto_parser* p);
/* One received byte at now_ms. On PROTO_GOT_FRAME the frame is in *out; on PROTO_GOT_ERROR the
 * reason is in p->error (bad checksum, bad length). Bytes outside frames are ignored. */
proto_result proto_feed(proto_parser* p, uint8_t byte, uint32_t now_ms, proto_frame* out);
/* Call periodically: PROTO_GOT_ERROR (p->error = PROTO_ERR_TRUNCATED) when a started frame
 * stalled for PROTO_BYTE_TIMEOUT_MS. */
proto_result proto_poll(proto_parser* p, uint32_t now_ms);
/* Encodes a frame into out (at least len + 4 bytes); returns its size, 0 if len is too big. */
size_t proto_encode(uint8_t cmd, const uint8_t* payload, uint8_t len, uint8_t* out);

#ifdef __cplusplus
}
#endif
#endif
