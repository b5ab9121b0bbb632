# feedback_generator: warnings -> haptic cues.
period: 3.0       # seconds between cues while a condition holds (thesis 3.3.3)
intensity: 255    # peak PWM duty of the cue
tick_hz: 20
cue_codes: [1, 4, 5, 7]  # Warning codes felt: help request, state lost, device lost, collision
