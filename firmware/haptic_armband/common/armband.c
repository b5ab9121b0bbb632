#include "armband.h"

static void reply(armband* a, uint8_t cmd, const uint8_t* payload, uint8_t len) {
  uint8_t buf[PROTO_MAX_LEN + 4];
  const size_t n = proto_encode(cmd, payload, len, buf);
  if (n && a->send) a->send(buf, n, a->user);
}

static void nack(armband* a, uint8_t error, uint8_t cmd) {
  const uint8_t p[2] = {error, cmd};
  ++a->errors;
  reply(a, PROTO_NACK, p, 2);
}

void armband_init(armband* a, armband_send_fn send, void* user, uint32_t now_ms) {
  proto_parser_init(&a->parser);
  pe_init(&a->engine);
  a->last_frame_ms = now_ms;
  a->host_alive = false;
  a->frames = a->errors = 0;
  a->send = send;
  a->user = user;
}

static void handle(armband* a, const proto_frame* f, uint32_t now_ms) {
  a->last_frame_ms = now_ms;
  a->host_alive = true;
  ++a->frames;
  switch (f->cmd) {
    case PROTO_HELLO: {
      const uint8_t v[3] = {PROTO_VERSION, ARMBAND_FW_MAJOR, ARMBAND_FW_MINOR};
      reply(a, PROTO_VERSION_REPLY, v, 3);
      return;
    }
    case PROTO_START_PATTERN:
      if (f->len != 3 && f->len != 4) { /* the identity byte is optional (version 1 hosts) */
        nack(a, PROTO_ERR_LENGTH, f->cmd);
        return;
      }
      if (!pe_start_identified(&a->engine, f->payload[1], f->payload[2], f->len == 4 ? f->payload[3] : 0, now_ms)) {
        nack(a, PROTO_ERR_ARGUMENT, f->cmd);
        return;
      }
      break;
    case PROTO_STOP:
      if (f->len != 1) {
        nack(a, PROTO_ERR_LENGTH, f->cmd);
        return;
      }
      pe_stop(&a->engine);
      break;
    case PROTO_PING:
      if (f->len != 1) {
        nack(a, PROTO_ERR_LENGTH, f->cmd);
        return;
      }
      break;
    default:
      nack(a, PROTO_ERR_UNKNOWN_COMMAND, f->cmd);
      return;
  }
  reply(a, (uint8_t)(PROTO_ACK_MASK | f->cmd), f->payload, 1); /* ACK with the sequence number */
}

void armband_rx(armband* a, uint8_t byte, uint32_t now_ms) {
  proto_frame f;
  const proto_result r = proto_feed(&a->parser, byte, now_ms, &f);
  if (r == PROTO_GOT_FRAME)
    handle(a, &f, now_ms);
  else if (r == PROTO_GOT_ERROR)
    nack(a, a->parser.error, 0);
}

void armband_tick(armband* a, uint32_t now_ms, uint8_t duty[PE_MOTORS]) {
  const bool was_active = a->engine.active;
  const uint8_t pattern = a->engine.pattern;
  if (proto_poll(&a->parser, now_ms) == PROTO_GOT_ERROR) nack(a, a->parser.error, 0);
  if (a->host_alive && (uint32_t)(now_ms - a->last_frame_ms) >= PROTO_WATCHDOG_MS) {
    a->host_alive = false; /* the host went silent: stop the motors */
    pe_stop(&a->engine);
  }
  if (!pe_update(&a->engine, now_ms, duty) && was_active && a->host_alive) {
    reply(a, PROTO_DONE, &pattern, 1);
  }
}
