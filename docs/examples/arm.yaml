# A small arm: six servos on one bus at 1 Mbps, fast replies, joint limits,
# and gentler gains on the wrist. Check it with `dxl apply arm.yaml --dry-run`.
bus:
  baud: 1M
  search: [57600]              # where servos may sit before the plan is applied
defaults:                      # every servo
  Return Delay Time: 0         # reply at once: 500 us saved per transaction
  Status Return Level: 2
  Operating Mode: 3            # Position Control
servos:
  - id: 1                      # base yaw
    model: XM540-W270
    items:
      Min Position Limit: 1024
      Max Position Limit: 3072
  - id: 2                      # shoulder
    model: XM540-W270
    items:
      Profile Velocity: 20rpm
      Profile Acceleration: 10
  - id: 3                      # elbow
    model: XM430-W350
    items:
      Position P Gain: 900
  - id: 4                      # wrist pitch
    model: XM430-W350
    items:
      Position P Gain: 640
      Position D Gain: 100
  - id: 5                      # wrist roll
    model: XM430-W210
    items:
      Drive Mode: 1            # reverse direction
  - id: 6                      # gripper
    model: XL430-W250
    items:
      Max Position Limit: 2900
      Min Position Limit: 1100
