/* Haptic armband firmware for the Arduino Uno (ATmega328P, 16 MHz).
 *
 * Motors (coin vibration motors behind the RAM driver boards, docs/hardware.md) on the four
 * hardware-PWM pins of two timers, so every motor has a true PWM duty:
 *   motor 0: Arduino pin 6  = PD6 = OC0A      motor 1: pin 5  = PD5 = OC0B
 *   motor 2: Arduino pin 9  = PB1 = OC1A      motor 3: pin 10 = PB2 = OC1B
 * Timer0 and Timer1 run 8-bit fast PWM at 16 MHz / 64 / 256 = 977 Hz. Duties 0 and 255 are
 * written as plain digital levels (as Arduino's analogWrite does): fast PWM cannot reach a
 * clean 0 % and simavr 1.6 mis-renders OCR = 255.
 * Timer2 gives a 1 kHz tick (millis). The UART (115200 baud, 8N1) receives into a ring buffer
 * from its interrupt, so serial input is never ignored while a pattern plays; the main loop
 * feeds the armband logic (common/armband.c) and updates the motors every 2 ms. */
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>

#include "armband.h"

#define BAUD 115200UL
#define RX_SIZE 64

static volatile uint32_t g_ms;
static volatile uint8_t g_rx[RX_SIZE];
static volatile uint8_t g_rx_head, g_rx_tail;

ISR(TIMER2_COMPA_vect) { ++g_ms; }

ISR(USART_RX_vect) {
  const uint8_t b = UDR0;
  const uint8_t next = (uint8_t)((g_rx_head + 1) % RX_SIZE);
  if (next != g_rx_tail) { /* full: drop (the host retries on a missing ACK) */
    g_rx[g_rx_head] = b;
    g_rx_head = next;
  }
}

static uint32_t millis(void) {
  uint32_t t;
  cli();
  t = g_ms;
  sei();
  return t;
}

static void uart_send(const uint8_t* bytes, size_t n, void* user) {
  size_t i;
  (void)user;
  for (i = 0; i < n; ++i) {
    while (!(UCSR0A & (1 << UDRE0))) {
    }
    UDR0 = bytes[i];
  }
}

/* One motor: 0 and 255 as digital levels, anything else as hardware PWM. */
static void set_motor(uint8_t k, uint8_t duty) {
  volatile uint8_t* port = k < 2 ? &PORTD : &PORTB;
  const uint8_t bit = k == 0 ? PD6 : k == 1 ? PD5 : k == 2 ? PB1 : PB2;
  volatile uint8_t* tccr = k < 2 ? &TCCR0A : &TCCR1A;
  const uint8_t com = k == 0 ? (1 << COM0A1) : k == 1 ? (1 << COM0B1) : k == 2 ? (1 << COM1A1) : (1 << COM1B1);
  if (duty == 0 || duty == 255) {
    *tccr &= (uint8_t)~com;
    if (duty)
      *port |= (uint8_t)(1 << bit);
    else
      *port &= (uint8_t) ~(1 << bit);
    return;
  }
  switch (k) {
    case 0:
      OCR0A = duty;
      break;
    case 1:
      OCR0B = duty;
      break;
    case 2:
      OCR1AL = duty;
      break;
    default:
      OCR1BL = duty;
      break;
  }
  *tccr |= com;
}

int main(void) {
  armband a;
  uint8_t duty[PE_MOTORS];
  uint32_t last_tick = 0;
  uint8_t k;

  DDRD |= (1 << PD6) | (1 << PD5);
  DDRB |= (1 << PB1) | (1 << PB2);
  TCCR0A = (1 << WGM01) | (1 << WGM00); /* fast PWM 8-bit, outputs off until a duty is set */
  TCCR0B = (1 << CS01) | (1 << CS00);   /* /64 */
  TCCR1A = (1 << WGM10);
  TCCR1B = (1 << WGM12) | (1 << CS11) | (1 << CS10); /* fast PWM 8-bit, /64 */
  TCCR2A = (1 << WGM21);                             /* CTC */
  TCCR2B = (1 << CS22);                              /* /64 */
  OCR2A = 249;                                       /* 16 MHz / 64 / 250 = 1 kHz */
  TIMSK2 = (1 << OCIE2A);
  UCSR0A = (1 << U2X0);
  UBRR0 = (uint16_t)((F_CPU / (8UL * BAUD)) - 1); /* 16: 117.6 kbaud, 2.1 % */
  UCSR0B = (1 << RXEN0) | (1 << TXEN0) | (1 << RXCIE0);
  UCSR0C = (1 << UCSZ01) | (1 << UCSZ00);
  for (k = 0; k < PE_MOTORS; ++k) set_motor(k, 0);
  set_sleep_mode(SLEEP_MODE_IDLE);
  sei();
  armband_init(&a, uart_send, 0, millis());

  for (;;) {
    while (g_rx_tail != g_rx_head) {
      const uint8_t b = g_rx[g_rx_tail];
      g_rx_tail = (uint8_t)((g_rx_tail + 1) % RX_SIZE);
      armband_rx(&a, b, millis());
    }
    const uint32_t now = millis();
    if ((uint32_t)(now - last_tick) >= 2) {
      last_tick = now;
      armband_tick(&a, now, duty);
      for (k = 0; k < PE_MOTORS; ++k) set_motor(k, duty[k]);
    }
    sleep_mode(); /* until the next tick or byte */
  }
}
