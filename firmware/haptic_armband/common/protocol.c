#include "protocol.h"

uint8_t proto_crc8(const uint8_t* data, size_t n) {
  uint8_t crc = 0;
  size_t i;
  for (i = 0; i < n; ++i) {
    uint8_t b;
    crc ^= data[i];
    for (b = 0; b < 8; ++b) crc = (crc & 0x80) ? (uint8_t)((crc << 1) ^ 0x07) : (uint8_t)(crc << 1);
  }
  return crc;
}

void proto_parser_init(proto_parser* p) {
  p->state = 0;
  p->len = p->pos = 0;
  p->start_ms = 0;
  p->error = PROTO_ERR_NONE;
}

proto_result proto_feed(proto_parser* p, uint8_t byte, uint32_t now_ms, proto_frame* out) {
  switch (p->state) {
    case 0:
      if (byte == PROTO_START) {
        p->state = 1;
        p->start_ms = now_ms;
      }
      return PROTO_NEED_MORE;
    case 1:
      if (byte == 0 || byte > PROTO_MAX_LEN) {
        p->state = 0;
        p->error = PROTO_ERR_LENGTH;
        return PROTO_GOT_ERROR;
      }
      p->len = byte;
      p->body[0] = byte;
      p->pos = 0;
      p->state = 2;
      return PROTO_NEED_MORE;
    case 2:
      p->body[1 + p->pos++] = byte;
      if (p->pos == p->len) p->state = 3;
      return PROTO_NEED_MORE;
    default: {
      uint8_t i;
      p->state = 0;
      if (proto_crc8(p->body, (size_t)p->len + 1) != byte) {
        p->error = PROTO_ERR_CHECKSUM;
        return PROTO_GOT_ERROR;
      }
      out->cmd = p->body[1];
      out->len = (uint8_t)(p->len - 1);
      for (i = 0; i < out->len; ++i) out->payload[i] = p->body[2 + i];
      return PROTO_GOT_FRAME;
    }
  }
}

proto_result proto_poll(proto_parser* p, uint32_t now_ms) {
  if (p->state != 0 && (uint32_t)(now_ms - p->start_ms) >= PROTO_BYTE_TIMEOUT_MS) {
    p->state = 0;
    p->error = PROTO_ERR_TRUNCATED;
    return PROTO_GOT_ERROR;
  }
  return PROTO_NEED_MORE;
}

size_t proto_encode(uint8_t cmd, const uint8_t* payload, uint8_t len, uint8_t* out) {
  uint8_t i;
  if (len + 1 > PROTO_MAX_LEN) return 0;
  out[0] = PROTO_START;
  out[1] = (uint8_t)(len + 1);
  out[2] = cmd;
  for (i = 0; i < len; ++i) out[3 + i] = payload[i];
  out[3 + len] = proto_crc8(out + 1, (size_t)len + 2);
  return (size_t)len + 4;
}
