# DYNAMIXEL-PRO, original firmware. Facts from the ROBOTIS e-manual; descriptions are our own.
# Format: see SCHEMA.md in this folder.
family: DYNAMIXEL-PRO
protocol: 2
sources:
- e-manual docs/en/dxl/pro/h54-200-s500-r.md, m42-10-s260-r.md, l54-50-s500-r.md, l54-30-s400-r.md, l42-10-s300-r.md
  (inline tables)
- e-manual docs/kr/dxl/pro/h54-100-s500-r.md, h42-20-s300-r.md, m54-60-s250-r.md (inline tables, per-model values)
- e-manual docs/en/dxl/pro/h54-100-s500-r.md, h42-20-s300-r.md, m54-60-s250-r.md, m54-40-s250-r.md, l54-30-s500-r.md,
  l54-50-s290-r.md (model numbers, resolution)
- e-manual _includes/en/dxl/control_table_0_pro.md (shared layout)
- e-manual _includes/en/dxl/control_table_8_baudrate_pro.md, control_table_11_opmode_pro.md, control_table_48_shutdown_pro.md
- e-manual _includes/en/dxl/control_table_596_goalposition_pro.md, control_table_600_goalvelocity_pro.md, control_table_604_goaltorque_pro.md,
  control_table_606_goalaccel_pro.md
baud_rates:
  0: 9600
  1: 57600
  2: 115200
  3: 1000000
  4: 2000000
  5: 3000000
  6: 4000000
  7: 4500000
  8: 10500000
operating_modes:
  0: Torque Control
  1: Velocity Control
  3: Position Control
  4: Extended Position Control
hardware_error_bits:
  0: Input Voltage Error
  1: Motor Hall Sensor Error
  2: Overheating Error
  3: Motor Encoder Error
  4: Electrical Shock Error
  5: Overload Error
items:
- name: Model Number
  address: 0
  size: 2
  access: R
  area: EEPROM
  initial: null
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: Product model number
- name: Model Information
  address: 2
  size: 4
  access: R
  area: EEPROM
  initial: null
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: Extra model information
- name: Firmware Version
  address: 6
  size: 1
  access: R
  area: EEPROM
  initial: null
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: Firmware revision
- name: ID
  address: 7
  size: 1
  access: RW
  area: EEPROM
  initial: 1
  min: 0
  max: 252
  unit: null
  scale: null
  signed: false
  description: Bus identifier of the servo
- name: Baud Rate
  address: 8
  size: 1
  access: RW
  area: EEPROM
  initial: 1
  min: 0
  max: 8
  unit: null
  scale: null
  signed: false
  description: Serial speed code (see baud_rates)
- name: Return Delay Time
  address: 9
  size: 1
  access: RW
  area: EEPROM
  initial: 250
  min: 0
  max: 255
  unit: us
  scale: 2
  signed: false
  description: Wait before answering a packet
- name: Operating Mode
  address: 11
  size: 1
  access: RW
  area: EEPROM
  initial: 3
  min: 0
  max: 4
  unit: null
  scale: null
  signed: false
  description: Control mode code (see operating_modes)
- name: Homing Offset
  address: 13
  size: 4
  access: RW
  area: EEPROM
  initial: 0
  min: -2147483648
  max: 2147483647
  unit: deg
  scale: 0.000717241
  signed: true
  description: Offset added to the reported position
- name: Moving Threshold
  address: 17
  size: 4
  access: RW
  area: EEPROM
  initial: 50
  min: 0
  max: 2147483647
  unit: rpm
  scale: 0.00199234
  signed: false
  description: Speed above which the servo counts as moving
- name: Temperature Limit
  address: 21
  size: 1
  access: RW
  area: EEPROM
  initial: 80
  min: 0
  max: 100
  unit: degC
  scale: 1
  signed: false
  description: Internal temperature that trips the overheat error
- name: Max Voltage Limit
  address: 22
  size: 2
  access: RW
  area: EEPROM
  initial: 400
  min: 0
  max: 400
  unit: V
  scale: 0.1
  signed: false
  description: Upper bound of the supply voltage window
- name: Min Voltage Limit
  address: 24
  size: 2
  access: RW
  area: EEPROM
  initial: 150
  min: 0
  max: 400
  unit: V
  scale: 0.1
  signed: false
  description: Lower bound of the supply voltage window
- name: Acceleration Limit
  address: 26
  size: 4
  access: RW
  area: EEPROM
  initial: null
  min: 0
  max: 2147483647
  unit: rev/min^2
  scale: 58000
  signed: false
  description: Ceiling for Goal Acceleration (motor side)
- name: Torque Limit
  address: 30
  size: 2
  access: RW
  area: EEPROM
  initial: null
  min: 0
  max: null
  unit: mA
  scale: 16.11328
  signed: false
  description: Ceiling for Goal Torque (current units)
- name: Velocity Limit
  address: 32
  size: 4
  access: RW
  area: EEPROM
  initial: null
  min: 0
  max: 2147483647
  unit: rpm
  scale: 0.00199234
  signed: false
  description: Ceiling for Goal Velocity
- name: Max Position Limit
  address: 36
  size: 4
  access: RW
  area: EEPROM
  initial: null
  min: null
  max: null
  unit: deg
  scale: 0.000717241
  signed: true
  description: Upper bound for Goal Position in position mode
- name: Min Position Limit
  address: 40
  size: 4
  access: RW
  area: EEPROM
  initial: null
  min: null
  max: null
  unit: deg
  scale: 0.000717241
  signed: true
  description: Lower bound for Goal Position in position mode
- name: External Port Mode
  address: 44
  size: 1
  count: 4
  first: 1
  access: RW
  area: EEPROM
  initial: 0
  min: 0
  max: 3
  unit: null
  scale: null
  signed: false
  description: Function of an auxiliary port (analog in, digital out/in)
- name: Shutdown
  address: 48
  size: 1
  access: RW
  area: EEPROM
  initial: 58
  min: 0
  max: 255
  unit: null
  scale: null
  signed: false
  description: Bit mask of errors that switch the torque off
- name: Indirect Address
  address: 49
  size: 2
  count: 256
  first: 1
  access: RW
  area: EEPROM
  initial: null
  min: 562
  max: 949
  unit: null
  scale: null
  signed: false
  description: Target address mirrored by the matching Indirect Data byte
- name: Torque Enable
  address: 562
  size: 1
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 1
  unit: null
  scale: null
  signed: false
  description: Motor power on/off; EEPROM is locked while on
- name: LED Red
  address: 563
  size: 1
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 255
  unit: null
  scale: null
  signed: false
  description: Red LED brightness
- name: LED Green
  address: 564
  size: 1
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 255
  unit: null
  scale: null
  signed: false
  description: Green LED brightness
- name: LED Blue
  address: 565
  size: 1
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 255
  unit: null
  scale: null
  signed: false
  description: Blue LED brightness
- name: Velocity I Gain
  address: 586
  size: 2
  access: RW
  area: RAM
  initial: null
  min: 0
  max: 65535
  unit: null
  scale: null
  signed: false
  description: Integral gain of the speed loop
- name: Velocity P Gain
  address: 588
  size: 2
  access: RW
  area: RAM
  initial: null
  min: 0
  max: 65535
  unit: null
  scale: null
  signed: false
  description: Proportional gain of the speed loop
- name: Position P Gain
  address: 594
  size: 2
  access: RW
  area: RAM
  initial: null
  min: 0
  max: 65535
  unit: null
  scale: null
  signed: false
  description: Proportional gain of the position loop
- name: Goal Position
  address: 596
  size: 4
  access: RW
  area: RAM
  initial: null
  min: null
  max: null
  unit: deg
  scale: 0.000717241
  signed: true
  limited_by: Max Position Limit
  description: Target position
- name: Goal Velocity
  address: 600
  size: 4
  access: RW
  area: RAM
  initial: 0
  min: null
  max: null
  unit: rpm
  scale: 0.00199234
  signed: true
  limited_by: Velocity Limit
  description: Target speed (speed cap in position modes)
- name: Goal Torque
  address: 604
  size: 2
  access: RW
  area: RAM
  initial: 0
  min: null
  max: null
  unit: mA
  scale: 16.11328
  signed: true
  limited_by: Torque Limit
  description: Target torque as motor current (cap in other modes)
- name: Goal Acceleration
  address: 606
  size: 4
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: null
  unit: rev/min^2
  scale: 58000
  signed: false
  limited_by: Acceleration Limit
  description: Target acceleration for profile moves (motor side)
- name: Moving
  address: 610
  size: 1
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: 1 while the servo is moving
- name: Present Position
  address: 611
  size: 4
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: deg
  scale: 0.000717241
  signed: true
  description: Measured position
- name: Present Velocity
  address: 615
  size: 4
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: rpm
  scale: 0.00199234
  signed: true
  description: Measured speed
- name: Present Current
  address: 621
  size: 2
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: mA
  scale: 16.11328
  signed: true
  description: Measured motor current
- name: Present Input Voltage
  address: 623
  size: 2
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: V
  scale: 0.1
  signed: false
  description: Measured supply voltage
- name: Present Temperature
  address: 625
  size: 1
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: degC
  scale: 1
  signed: false
  description: Measured internal temperature
- name: External Port Data
  address: 626
  size: 2
  count: 4
  first: 1
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 4095
  unit: null
  scale: null
  signed: false
  description: Value of an auxiliary port (read-only in input modes)
- name: Indirect Data
  address: 634
  size: 1
  count: 256
  first: 1
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 255
  unit: null
  scale: null
  signed: false
  description: Byte forwarded to the address held in the matching Indirect Address
- name: Registered Instruction
  address: 890
  size: 1
  access: R
  area: RAM
  initial: 0
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: 1 while a REG_WRITE waits for ACTION
- name: Status Return Level
  address: 891
  size: 1
  access: RW
  area: RAM
  initial: 2
  min: 0
  max: 2
  unit: null
  scale: null
  signed: false
  description: Which instructions get a status packet
- name: Hardware Error Status
  address: 892
  size: 1
  access: R
  area: RAM
  initial: 0
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: Bit field of active hardware errors (see hardware_error_bits)
models:
- name: H54-200-S500-R
  number: 54024
  overrides:
    Model Number: {initial: 54024}
    Homing Offset: {scale: 0.000717241}
    Goal Position: {scale: 0.000717241, min: -250961, max: 250961}
    Present Position: {scale: 0.000717241}
    Max Position Limit: {scale: 0.000717241, initial: 250961, min: -250961, max: 250961}
    Min Position Limit: {scale: 0.000717241, initial: -250961, min: -250961, max: 250961}
    Moving Threshold: {scale: 0.00199234}
    Velocity Limit: {scale: 0.00199234, initial: 17000}
    Goal Velocity: {scale: 0.00199234}
    Present Velocity: {scale: 0.00199234}
    Torque Limit: {scale: 16.11328, initial: 620, max: 1860}
    Goal Torque: {scale: 16.11328}
    Present Current: {scale: 16.11328}
    Velocity I Gain: {initial: 14}
    Velocity P Gain: {initial: 399}
    Position P Gain: {initial: 32}
  omit: []
  notes: null
- name: H54-100-S500-R
  number: 53768
  overrides:
    Model Number: {initial: 53768}
    Homing Offset: {scale: 0.000717241}
    Goal Position: {scale: 0.000717241, min: -250961, max: 250961}
    Present Position: {scale: 0.000717241}
    Max Position Limit: {scale: 0.000717241, initial: 250961, min: -250961, max: 250961}
    Min Position Limit: {scale: 0.000717241, initial: -250961, min: -250961, max: 250961}
    Moving Threshold: {scale: 0.00199234}
    Velocity Limit: {scale: 0.00199234, initial: 17000}
    Goal Velocity: {scale: 0.00199234}
    Present Velocity: {scale: 0.00199234}
    Torque Limit: {scale: 16.11328, initial: 310, max: 930}
    Goal Torque: {scale: 16.11328}
    Present Current: {scale: 16.11328}
    Velocity I Gain: {initial: 16}
    Velocity P Gain: {initial: 256}
    Position P Gain: {initial: 32}
  omit: []
  notes: Per-model values from the Korean page of the same revision (English stored copy is older and has no values).
- name: H42-20-S300-R
  number: 51200
  overrides:
    Model Number: {initial: 51200}
    Homing Offset: {scale: 0.001185185}
    Goal Position: {scale: 0.001185185, min: -151875, max: 151875}
    Present Position: {scale: 0.001185185}
    Max Position Limit: {scale: 0.001185185, initial: 151875, min: -151875, max: 151875}
    Min Position Limit: {scale: 0.001185185, initial: -151875, min: -151875, max: 151875}
    Moving Threshold: {scale: 0.00329218}
    Velocity Limit: {scale: 0.00329218, initial: 10300}
    Goal Velocity: {scale: 0.00329218}
    Present Velocity: {scale: 0.00329218}
    Torque Limit: {scale: 4.02832, initial: 465, max: 1395}
    Goal Torque: {scale: 4.02832}
    Present Current: {scale: 4.02832}
    Velocity I Gain: {initial: 40}
    Velocity P Gain: {initial: 440}
    Position P Gain: {initial: 32}
    Acceleration Limit: {initial: 255}
  omit: []
  notes: Per-model values from the Korean page of the same revision.
- name: M54-60-S250-R
  number: 46352
  overrides:
    Model Number: {initial: 46352}
    Homing Offset: {scale: 0.001431884}
    Goal Position: {scale: 0.001431884, min: -125708, max: 125708}
    Present Position: {scale: 0.001431884}
    Max Position Limit: {scale: 0.001431884, initial: 125708, min: -125708, max: 125708}
    Min Position Limit: {scale: 0.001431884, initial: -125708, min: -125708, max: 125708}
    Moving Threshold: {scale: 0.00397746}
    Velocity Limit: {scale: 0.00397746, initial: 8000}
    Goal Velocity: {scale: 0.00397746}
    Present Velocity: {scale: 0.00397746}
    Torque Limit: {scale: 16.11328, initial: 180, max: 540}
    Goal Torque: {scale: 16.11328}
    Present Current: {scale: 16.11328}
    Velocity I Gain: {initial: 16}
    Velocity P Gain: {initial: 256}
    Position P Gain: {initial: 32}
  omit: []
  notes: Per-model values from the Korean page.
- name: M54-40-S250-R
  number: 46096
  overrides:
    Model Number: {initial: 46096}
    Homing Offset: {scale: 0.001431884}
    Goal Position: {scale: 0.001431884, min: -125708, max: 125708}
    Present Position: {scale: 0.001431884}
    Max Position Limit: {scale: 0.001431884, initial: 125708, min: -125708, max: 125708}
    Min Position Limit: {scale: 0.001431884, initial: -125708, min: -125708, max: 125708}
    Moving Threshold: {scale: 0.00397746}
    Velocity Limit: {scale: 0.00397746}
    Goal Velocity: {scale: 0.00397746}
    Present Velocity: {scale: 0.00397746}
    Torque Limit: {scale: 16.11328}
    Goal Torque: {scale: 16.11328}
    Present Current: {scale: 16.11328}
  omit: []
  notes: No page revision with per-model initial values was found; Torque/Velocity Limit and gain defaults unknown.
    Position range derived from the 251,417 pulse/rev resolution; scales from the shared PRO includes.
- name: M42-10-S260-R
  number: 43288
  overrides:
    Model Number: {initial: 43288}
    Homing Offset: {scale: 0.001367849}
    Goal Position: {scale: 0.001367849, min: -131593, max: 131593}
    Present Position: {scale: 0.001367849}
    Max Position Limit: {scale: 0.001367849, initial: 131593, min: -131593, max: 131593}
    Min Position Limit: {scale: 0.001367849, initial: -131593, min: -131593, max: 131593}
    Moving Threshold: {scale: 0.00389076}
    Velocity Limit: {scale: 0.00389076, initial: 8000}
    Goal Velocity: {scale: 0.00389076}
    Present Velocity: {scale: 0.00389076}
    Torque Limit: {scale: 4.02832, initial: 300, max: 900}
    Goal Torque: {scale: 4.02832}
    Present Current: {scale: 4.02832}
    Velocity I Gain: {initial: 72}
    Velocity P Gain: {initial: 520}
    Position P Gain: {initial: 32}
  omit: []
  notes: null
- name: L54-50-S500-R
  number: 38152
  overrides:
    Model Number: {initial: 38152}
    Homing Offset: {scale: 0.00099617}
    Goal Position: {scale: 0.00099617, min: -180692, max: 180692}
    Present Position: {scale: 0.00099617}
    Max Position Limit: {scale: 0.00099617, initial: 180692, min: -180692, max: 180692}
    Min Position Limit: {scale: 0.00099617, initial: -180692, min: -180692, max: 180692}
    Moving Threshold: {scale: 0.00199234}
    Velocity Limit: {scale: 0.00199234, initial: 8000}
    Goal Velocity: {scale: 0.00199234}
    Present Velocity: {scale: 0.00199234}
    Torque Limit: {scale: 16.11328, initial: 120, max: 360}
    Goal Torque: {scale: 16.11328}
    Present Current: {scale: 16.11328}
    Velocity I Gain: {initial: 16}
    Velocity P Gain: {initial: 256}
    Position P Gain: {initial: 32}
  omit: []
  notes: null
- name: L54-30-S500-R
  number: 37896
  overrides:
    Model Number: {initial: 37896}
    Homing Offset: {scale: 0.00099617}
    Goal Position: {scale: 0.00099617, min: -180692, max: 180692}
    Present Position: {scale: 0.00099617}
    Max Position Limit: {scale: 0.00099617, initial: 180692, min: -180692, max: 180692}
    Min Position Limit: {scale: 0.00099617, initial: -180692, min: -180692, max: 180692}
    Moving Threshold: {scale: 0.00199234}
    Velocity Limit: {scale: 0.00199234}
    Goal Velocity: {scale: 0.00199234}
    Present Velocity: {scale: 0.00199234}
    Torque Limit: {scale: 16.11328}
    Goal Torque: {scale: 16.11328}
    Present Current: {scale: 16.11328}
  omit: []
  notes: 'Only the include-style page was found: defaults for limits/gains unknown. Range derived from 361,384 pulse/rev.'
- name: L54-50-S290-R
  number: 38176
  overrides:
    Model Number: {initial: 38176}
    Homing Offset: {scale: 0.001733336}
    Goal Position: {scale: 0.001733336, min: -103846, max: 103846}
    Present Position: {scale: 0.001733336}
    Max Position Limit: {scale: 0.001733336, initial: 103846, min: -103846, max: 103846}
    Min Position Limit: {scale: 0.001733336, initial: -103846, min: -103846, max: 103846}
    Moving Threshold: {scale: 0.00346667}
    Velocity Limit: {scale: 0.00346667}
    Goal Velocity: {scale: 0.00346667}
    Present Velocity: {scale: 0.00346667}
    Torque Limit: {scale: 16.11328}
    Goal Torque: {scale: 16.11328}
    Present Current: {scale: 16.11328}
  omit: []
  notes: 'Only the include-style page was found: defaults for limits/gains unknown. Range derived from 207,692 pulse/rev.'
- name: L54-30-S400-R
  number: 37928
  overrides:
    Model Number: {initial: 37928}
    Homing Offset: {scale: 0.001248288}
    Goal Position: {scale: 0.001248288, min: -144197, max: 144197}
    Present Position: {scale: 0.001248288}
    Max Position Limit: {scale: 0.001248288, initial: 144197, min: -144197, max: 144197}
    Min Position Limit: {scale: 0.001248288, initial: -144197, min: -144197, max: 144197}
    Moving Threshold: {scale: 0.00249657}
    Velocity Limit: {scale: 0.00249657, initial: 9000}
    Goal Velocity: {scale: 0.00249657}
    Present Velocity: {scale: 0.00249657}
    Torque Limit: {scale: 16.11328, initial: 100, max: 300}
    Goal Torque: {scale: 16.11328}
    Present Current: {scale: 16.11328}
    Velocity I Gain: {initial: 16}
    Velocity P Gain: {initial: 412}
    Position P Gain: {initial: 200}
  omit: []
  notes: null
- name: L42-10-S300-R
  number: 35072
  overrides:
    Model Number: {initial: 35072}
    Homing Offset: {scale: 0.087890625}
    Goal Position: {scale: 0.087890625, min: -2047, max: 2048}
    Present Position: {scale: 0.087890625}
    Max Position Limit: {scale: 0.087890625, initial: 2048, min: -2047, max: 2048}
    Min Position Limit: {scale: 0.087890625, initial: -2047, min: -2047, max: 2048}
    Moving Threshold: {scale: null, initial: 10, unit: null}
    Velocity Limit: {scale: null, unit: null}
    Goal Velocity: {scale: null, unit: null}
    Present Velocity: {scale: null, unit: null}
    Torque Limit: {scale: null, initial: 987, max: 987, unit: null}
    Goal Torque: {scale: null, unit: null}
    Present Current: {scale: null, unit: null}
    Velocity I Gain: {initial: 40}
    Velocity P Gain: {initial: 440}
    Position P Gain: {initial: 64}
    Operating Mode: {min: 1, max: 3}
    Acceleration Limit: {unit: null, scale: null}
    Goal Acceleration: {unit: null, scale: null}
    Shutdown: {initial: 30}
  omit: []
  notes: Only modes 1 (velocity) and 3 (position) are valid. The page gives no units for speed, current or acceleration,
    so those are left raw. Position is 4096 pulse/rev (-2047..2048).
notes:
- Original (non-(A)) PRO firmware. The DynamixelSDK has no model file for it (dynamixel.model lists none of these
  numbers), so every fact here is from the e-manual.
- 'Baud Rate: the inline tables give range 0~13, but the baud-rate table has codes 0..8 only; we use 0..8.'
- 'Return Delay Time: PRO pages give no unit; we use 2 us per step as on the PRO(A)/P pages (Protocol 2.0 convention).'
- 'External Port Data: the e-manual access is R/RW (read-only when the port is an input); recorded as RW.'
- 'Goal Acceleration: the include gives -2,147,483,647 ~ 2,147,483,647, the product tables 0 ~ Acceleration Limit;
  we follow the product tables (unsigned, min 0).'
- Acceleration unit 58,000 rev/min^2 is at the motor (before the gearbox) per the include; velocity scales are output
  rpm per the Goal Velocity include.
- 'Torque Limit generic include says 0~32,767; per-model maxima come from the inline tables. Current scale: PRO
  54 = 33000/2048 mA, PRO 42 = 8250/2048 mA.'
- 'Position: degree scale = 360 / (pulses per revolution); per-model scale and range in overrides.'
- Indirect Address k defaults to 633+k (634..889); initial left null because it differs per copy.
- Several stored English pages are an older revision that only includes control_table_0_pro.md; where a newer inline
  table (English or Korean) exists we used it.
