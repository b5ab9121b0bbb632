/* haptic_sim: runs the real firmware ELF in a simulated ATmega328P (libsimavr), connects its
 * UART0 to a pseudo-terminal (linked at --pty PATH, so a host program or the haptic driver can
 * open it like /dev/ttyACM0), and traces the four motor pins over simulated time.
 *
 * The motor signals are rebuilt from the chip's registers once per simulated millisecond, as
 * the pins carry them: a pin whose compare-output bits are set carries fast PWM with duty
 * (OCR + 1) / 256; otherwise its PORT bit as a digital level (0 or 255). (simavr 1.6 traces
 * PWM pins wrongly after PORTB writes and renders OCR = 255 as low: docs/platform_notes.md, simavr.)
 *
 *   haptic_sim --elf FILE [--pty PATH] [--trace FILE.csv] [--duration SECONDS] [--fast]
 * The trace has one line per change: sim_ms,duty0,duty1,duty2,duty3. --fast replaces the
 * real-time sleep of the firmware's idle sleep (about 30x faster; only for runs without a host
 * on the pty). Stops after --duration of simulated time, or on SIGTERM/SIGINT. */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <pty.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <termios.h>
#include <unistd.h>

#include <simavr/avr_uart.h>
#include <simavr/sim_avr.h>
#include <simavr/sim_elf.h>

static volatile sig_atomic_t g_stop = 0;
static void on_signal(int s) {
  (void)s;
  g_stop = 1;
}

static int g_master = -1;
static int g_xon = 1;
static uint8_t g_in[1024];
static size_t g_in_head = 0, g_in_tail = 0;

static void uart_out(struct avr_irq_t* irq, uint32_t value, void* param) {
  (void)irq;
  (void)param;
  const uint8_t b = (uint8_t)value;
  if (g_master >= 0) {
    ssize_t r = write(g_master, &b, 1);
    (void)r; /* no reader yet: the byte is lost, as on a real unopened port */
  }
}
static void uart_xon(struct avr_irq_t* irq, uint32_t value, void* param) {
  (void)irq;
  (void)value;
  (void)param;
  g_xon = 1;
}
static void uart_xoff(struct avr_irq_t* irq, uint32_t value, void* param) {
  (void)irq;
  (void)value;
  (void)param;
  g_xon = 0;
}
static void no_sleep(avr_t* avr, avr_cycle_count_t howLong) {
  (void)avr;
  (void)howLong;
}

static int duty_of(avr_t* avr, uint8_t tccr, uint8_t com_bit, uint8_t ocr, uint8_t port, uint8_t bit) {
  if (avr->data[tccr] & (1 << com_bit)) return avr->data[ocr] + 1 >= 256 ? 255 : avr->data[ocr] + 1;
  return (avr->data[port] & (1 << bit)) ? 255 : 0;
}

int main(int argc, char** argv) {
  const char *elf_path = NULL, *pty_link = NULL, *trace_path = NULL;
  double duration = 0;
  int fast = 0, i;
  for (i = 1; i < argc; ++i) {
    if (!strcmp(argv[i], "--elf") && i + 1 < argc)
      elf_path = argv[++i];
    else if (!strcmp(argv[i], "--pty") && i + 1 < argc)
      pty_link = argv[++i];
    else if (!strcmp(argv[i], "--trace") && i + 1 < argc)
      trace_path = argv[++i];
    else if (!strcmp(argv[i], "--duration") && i + 1 < argc)
      duration = atof(argv[++i]);
    else if (!strcmp(argv[i], "--fast"))
      fast = 1;
    else {
      fprintf(stderr, "usage: haptic_sim --elf FILE [--pty PATH] [--trace FILE.csv] [--duration SECONDS] [--fast]\n");
      return !strcmp(argv[i], "--help") || !strcmp(argv[i], "-h") ? 0 : 2;
    }
  }
  if (!elf_path) {
    fprintf(stderr, "haptic_sim: --elf is required\n");
    return 2;
  }
  elf_firmware_t fw;
  memset(&fw, 0, sizeof fw);
  if (elf_read_firmware(elf_path, &fw) != 0) {
    fprintf(stderr, "haptic_sim: cannot read firmware '%s'\n", elf_path);
    return 2;
  }
  avr_t* avr = avr_make_mcu_by_name("atmega328p");
  if (!avr) {
    fprintf(stderr, "haptic_sim: simavr has no atmega328p\n");
    return 2;
  }
  avr_init(avr);
  fw.frequency = 16000000;
  avr_load_firmware(avr, &fw);
  avr->log = 0;
  if (fast) avr->sleep = no_sleep;

  if (pty_link) {
    int slave;
    char name[128];
    if (openpty(&g_master, &slave, name, NULL, NULL) != 0) {
      fprintf(stderr, "haptic_sim: openpty failed: %s\n", strerror(errno));
      return 2;
    }
    struct termios t;
    tcgetattr(slave, &t);
    cfmakeraw(&t);
    tcsetattr(slave, TCSANOW, &t);
    fcntl(g_master, F_SETFL, fcntl(g_master, F_GETFL) | O_NONBLOCK);
    unlink(pty_link);
    if (symlink(name, pty_link) != 0) {
      fprintf(stderr, "haptic_sim: cannot link %s -> %s: %s\n", pty_link, name, strerror(errno));
      return 2;
    }
    /* Keep the slave open: the link stays usable while hosts open and close it. */
    fprintf(stderr, "haptic_sim: UART0 on %s (%s)\n", pty_link, name);
  }
  avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT), uart_out, NULL);
  avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XON), uart_xon, NULL);
  avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XOFF), uart_xoff, NULL);
  avr_irq_t* uart_in = avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT);

  FILE* trace = trace_path ? fopen(trace_path, "w") : NULL;
  if (trace_path && !trace) {
    fprintf(stderr, "haptic_sim: cannot write %s\n", trace_path);
    return 2;
  }
  if (trace) fprintf(trace, "sim_ms,duty0,duty1,duty2,duty3\n");
  signal(SIGTERM, on_signal);
  signal(SIGINT, on_signal);
  const avr_cycle_count_t per_ms = 16000;
  avr_cycle_count_t next_ms = per_ms;
  uint64_t ms = 0;
  int last[4] = {-1, -1, -1, -1};
  int state = cpu_Running;
  while (!g_stop && state != cpu_Done && state != cpu_Crashed) {
    state = avr_run(avr);
    if (avr->cycle < next_ms) continue;
    next_ms += per_ms;
    ++ms;
    if (g_master >= 0) { /* host -> UART, paced by the UART's flow control */
      uint8_t buf[64];
      const ssize_t n = read(g_master, buf, sizeof buf);
      for (ssize_t k = 0; k < n && (g_in_head + 1) % sizeof g_in != g_in_tail; ++k) {
        g_in[g_in_head] = buf[k];
        g_in_head = (g_in_head + 1) % sizeof g_in;
      }
      while (g_xon && g_in_tail != g_in_head) {
        avr_raise_irq(uart_in, g_in[g_in_tail]);
        g_in_tail = (g_in_tail + 1) % sizeof g_in;
      }
    }
    /* Register addresses in data space (ATmega328P datasheet). */
    const int d[4] = {duty_of(avr, 0x44, 7, 0x47, 0x2B, 6), duty_of(avr, 0x44, 5, 0x48, 0x2B, 5),
                      duty_of(avr, 0x80, 7, 0x88, 0x25, 1), duty_of(avr, 0x80, 5, 0x8A, 0x25, 2)};
    if (trace && (d[0] != last[0] || d[1] != last[1] || d[2] != last[2] || d[3] != last[3])) {
      fprintf(trace, "%llu,%d,%d,%d,%d\n", (unsigned long long)ms, d[0], d[1], d[2], d[3]);
      fflush(trace);
      memcpy(last, d, sizeof last);
    }
    if (duration > 0 && ms >= (uint64_t)(duration * 1000)) break;
  }
  if (trace) fclose(trace);
  if (pty_link) unlink(pty_link);
  fprintf(stderr, "haptic_sim: %llu ms simulated, cpu state %d\n", (unsigned long long)ms, state);
  return state == cpu_Crashed ? 1 : 0;
}
