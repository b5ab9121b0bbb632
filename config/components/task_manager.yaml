# task_manager: hand position + fingers-spread -> target.
hand_timeout: 0.5        # seconds: an older hand position cannot select a target
hand_to_map:             # map = offset + scale * R(yaw) * hand
  offset: [0.0, 0.0]
  scale: 1.0
  yaw: 0.0
