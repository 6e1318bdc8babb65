# DYNAMIXEL-Y. Facts from the ROBOTIS e-manual and DynamixelSDK model files; descriptions are our own.
# Format: see SCHEMA.md in this folder.
family: DYNAMIXEL-Y
protocol: 2
sources:
- e-manual docs/en/dxl/y/ym070-210-{m001,b001,r051,r099,a051,a099}-rh.md
- e-manual docs/en/dxl/y/ym080-230-{m001,b001,r051,r099,a051,a099}-rh.md
- e-manual _includes/en/dxl/y/control_table_12_baud_rate.md, control_table_33_operating_mode.md, control_table_8_bus_watchdog.md,
  control_table_153_error_code.md, control_table_532_goal_position.md
- DynamixelSDK control_table/ym070_210_*.model, ym080_230_*.model (one identical file for all twelve)
baud_rates:
  0: 9600
  1: 57600
  2: 115200
  3: 1000000
  4: 2000000
  5: 3000000
  6: 4000000
  7: 4500000
  8: 6000000
  9: 10500000
operating_modes:
  0: Current Control
  1: Velocity Control
  3: Position Control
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
  description: Product model number (DYNAMIXEL 2.0 value)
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
- name: Bus Watchdog
  address: 8
  size: 2
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 127
  unit: ms
  scale: 20
  signed: true
  description: Stop if the bus is silent this long (0 = off, -1 = tripped)
- name: Secondary(Shadow) ID
  address: 10
  size: 1
  access: RW
  area: EEPROM
  initial: 255
  min: 0
  max: 255
  unit: null
  scale: null
  signed: false
  description: Extra group ID for shared writes (255 = off)
- name: Protocol Type
  address: 11
  size: 1
  access: RW
  area: EEPROM
  initial: 2
  min: 2
  max: 10
  unit: null
  scale: null
  signed: false
  description: 'Bus protocol: 2 = DYNAMIXEL 2.0, 10 = Modbus-RTU'
- name: Baud Rate (Bus)
  address: 12
  size: 1
  access: RW
  area: EEPROM
  initial: 1
  min: 0
  max: 9
  unit: null
  scale: null
  signed: false
  description: Serial speed code (see baud_rates)
- name: Return Delay Time
  address: 13
  size: 1
  access: RW
  area: EEPROM
  initial: 250
  min: 0
  max: 254
  unit: us
  scale: 2
  signed: false
  description: Wait before answering a packet
- name: Status Return Level
  address: 15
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
- name: Registered Instruction
  address: 16
  size: 1
  access: R
  area: RAM
  initial: 0
  min: 0
  max: 1
  unit: null
  scale: null
  signed: false
  description: 1 while a REG_WRITE waits for ACTION
- name: Drive Mode
  address: 32
  size: 1
  access: RW
  area: EEPROM
  initial: 0
  min: 0
  max: 77
  unit: null
  scale: null
  signed: false
  description: Direction, profile and brake option bits
- name: Operating Mode
  address: 33
  size: 1
  access: RW
  area: EEPROM
  initial: 3
  min: 0
  max: 3
  unit: null
  scale: null
  signed: false
  description: Control mode code (see operating_modes)
- name: Startup Configuration
  address: 34
  size: 1
  access: RW
  area: EEPROM
  initial: 0
  min: 0
  max: 1
  unit: null
  scale: null
  signed: false
  description: Boot options
- name: Position Limit Threshold
  address: 38
  size: 2
  access: RW
  area: EEPROM
  initial: 0
  min: 0
  max: 32767
  unit: deg
  scale: 0.0006866455078
  signed: false
  description: Allowed overshoot past the position limits before an error
- name: In-Position Threshold
  address: 40
  size: 4
  access: RW
  area: EEPROM
  initial: null
  min: 0
  max: 2147483647
  unit: deg
  scale: 0.0006866455078
  signed: false
  description: Position error counted as arrived
- name: Following Error Threshold
  address: 44
  size: 4
  access: RW
  area: EEPROM
  initial: 0
  min: 0
  max: 2147483647
  unit: deg
  scale: 0.0006866455078
  signed: false
  description: Position error that raises a following error (0 = off)
- name: Moving Threshold
  address: 48
  size: 4
  access: RW
  area: EEPROM
  initial: null
  min: 0
  max: 2147483647
  unit: null
  scale: null
  signed: false
  description: Speed above which the servo counts as moving (5 pulse/ms steps)
- name: Homing Offset
  address: 52
  size: 4
  access: RW
  area: EEPROM
  initial: 0
  min: -2147483648
  max: 2147483647
  unit: deg
  scale: 0.0006866455078
  signed: true
  description: Offset added to the reported position
- name: Inverter Temperature Limit
  address: 56
  size: 1
  access: RW
  area: EEPROM
  initial: 80
  min: 0
  max: 100
  unit: degC
  scale: 1
  signed: false
  description: Drive electronics temperature that trips an error
- name: Motor Temperature Limit
  address: 57
  size: 1
  access: RW
  area: EEPROM
  initial: null
  min: 0
  max: 100
  unit: degC
  scale: 1
  signed: false
  description: Motor temperature that trips an error
- name: Max Voltage Limit
  address: 60
  size: 2
  access: RW
  area: EEPROM
  initial: 320
  min: 240
  max: 400
  unit: V
  scale: 0.1
  signed: false
  description: Upper bound of the supply voltage window
- name: Min Voltage Limit
  address: 62
  size: 2
  access: RW
  area: EEPROM
  initial: 160
  min: 160
  max: 400
  unit: V
  scale: 0.1
  signed: false
  description: Lower bound of the supply voltage window
- name: PWM Limit
  address: 64
  size: 2
  access: RW
  area: EEPROM
  initial: 1000
  min: 0
  max: 1000
  unit: '%'
  scale: 0.1
  signed: false
  description: Ceiling for Goal PWM
- name: Current Limit
  address: 66
  size: 2
  access: RW
  area: EEPROM
  initial: null
  min: 0
  max: null
  unit: A
  scale: 0.01
  signed: false
  description: Ceiling for Goal Current
- name: Acceleration Limit
  address: 68
  size: 4
  access: RW
  area: EEPROM
  initial: null
  min: 0
  max: null
  unit: rev/min^2
  scale: 10
  signed: false
  description: Ceiling for Profile Acceleration
- name: Velocity Limit
  address: 72
  size: 4
  access: RW
  area: EEPROM
  initial: null
  min: 0
  max: null
  unit: rpm
  scale: 0.01
  signed: false
  description: Ceiling for Goal Velocity and Profile Velocity
- name: Max Position Limit
  address: 76
  size: 4
  access: RW
  area: EEPROM
  initial: 262144
  min: -2147483648
  max: 2147483647
  unit: deg
  scale: 0.0006866455078
  signed: true
  description: Upper bound for Goal Position in position mode
- name: Min Position Limit
  address: 84
  size: 4
  access: RW
  area: EEPROM
  initial: -262144
  min: -2147483648
  max: 2147483647
  unit: deg
  scale: 0.0006866455078
  signed: true
  description: Lower bound for Goal Position in position mode
- name: Electronic GearRatio Numerator
  address: 96
  size: 4
  access: RW
  area: EEPROM
  initial: null
  min: 1
  max: 1045576
  unit: null
  scale: null
  signed: false
  description: Numerator of the output/encoder scaling ratio
- name: Electronic GearRatio Denominator
  address: 100
  size: 4
  access: RW
  area: EEPROM
  initial: 1
  min: 1
  max: 1045576
  unit: null
  scale: null
  signed: false
  description: Denominator of the output/encoder scaling ratio
- name: Safe Stop Time
  address: 104
  size: 2
  access: RW
  area: EEPROM
  initial: 200
  min: 0
  max: 32767
  unit: ms
  scale: 1
  signed: false
  description: Deceleration time used for a safe stop
- name: Brake Delay
  address: 106
  size: 2
  access: RW
  area: EEPROM
  initial: null
  min: 0
  max: 32767
  unit: ms
  scale: 1
  signed: false
  description: Wait between torque off and brake engage
- name: Goal Update Delay
  address: 108
  size: 2
  access: RW
  area: EEPROM
  initial: null
  min: 0
  max: 32767
  unit: ms
  scale: 1
  signed: false
  description: Wait after torque on before goals are accepted (brake release)
- name: Overexcitation Voltage
  address: 110
  size: 1
  access: RW
  area: EEPROM
  initial: 100
  min: 0
  max: 100
  unit: '%'
  scale: 1
  signed: false
  description: Brake coil voltage while releasing
- name: Normal Excitation Voltage
  address: 111
  size: 1
  access: RW
  area: EEPROM
  initial: null
  min: 0
  max: 100
  unit: '%'
  scale: 1
  signed: false
  description: Brake coil holding voltage after release
- name: Overexcitation Time
  address: 112
  size: 2
  access: RW
  area: EEPROM
  initial: null
  min: 0
  max: 32767
  unit: ms
  scale: 1
  signed: false
  description: How long the release voltage is applied
- name: Present Velocity LPF Frequency
  address: 132
  size: 2
  access: RW
  area: EEPROM
  initial: 0
  min: 0
  max: 32767
  unit: null
  scale: null
  signed: false
  description: Cut-off of the speed feedback filter, 0.1 Hz steps (0 = off)
- name: Goal Current LPF Frequency
  address: 134
  size: 2
  access: RW
  area: EEPROM
  initial: 0
  min: 0
  max: 32767
  unit: null
  scale: null
  signed: false
  description: Cut-off of the current command filter, 0.1 Hz steps (0 = off)
- name: Position FF LPF Time
  address: 136
  size: 2
  access: RW
  area: EEPROM
  initial: 0
  min: 0
  max: 512
  unit: ms
  scale: 0.2
  signed: false
  description: Filter time of the position feedforward
- name: Velocity FF LPF Time
  address: 138
  size: 2
  access: RW
  area: EEPROM
  initial: 0
  min: 0
  max: 512
  unit: ms
  scale: 0.2
  signed: false
  description: Filter time of the velocity feedforward
- name: Controller State
  address: 152
  size: 1
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: State of the drive state machine
- name: Error Code
  address: 153
  size: 1
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: Code of the active error (0 = none)
- name: Error Code History
  address: 154
  size: 1
  count: 16
  first: 1
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: Recent error codes, newest first
- name: Hybrid Save
  address: 170
  size: 1
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 2
  unit: null
  scale: null
  signed: false
  description: Store or restore the hybrid (gain/profile) items
- name: Velocity I Gain
  address: 212
  size: 4
  access: RW
  area: RAM
  initial: null
  min: 0
  max: 2147483647
  unit: null
  scale: null
  signed: false
  description: Integral gain of the speed loop (hybrid item)
- name: Velocity P Gain
  address: 216
  size: 4
  access: RW
  area: RAM
  initial: null
  min: 0
  max: 2147483647
  unit: null
  scale: null
  signed: false
  description: Proportional gain of the speed loop (hybrid item)
- name: Velocity FF Gain
  address: 220
  size: 4
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 2147483647
  unit: null
  scale: null
  signed: false
  description: Feedforward gain of the speed loop (hybrid item)
- name: Position D Gain
  address: 224
  size: 4
  access: RW
  area: RAM
  initial: null
  min: 0
  max: 2147483647
  unit: null
  scale: null
  signed: false
  description: Derivative gain of the position loop (hybrid item)
- name: Position I Gain
  address: 228
  size: 4
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 2147483647
  unit: null
  scale: null
  signed: false
  description: Integral gain of the position loop (hybrid item)
- name: Position P Gain
  address: 232
  size: 4
  access: RW
  area: RAM
  initial: 6283185
  min: 0
  max: 2147483647
  unit: null
  scale: null
  signed: false
  description: Proportional gain of the position loop (hybrid item)
- name: Position FF Gain
  address: 236
  size: 4
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 2147483647
  unit: null
  scale: null
  signed: false
  description: Feedforward gain of the position loop (hybrid item)
- name: Profile Acceleration
  address: 240
  size: 4
  access: RW
  area: RAM
  initial: null
  min: 0
  max: null
  unit: rev/min^2
  scale: 10
  signed: false
  limited_by: Acceleration Limit
  description: Acceleration of the motion profile (hybrid item)
- name: Profile Velocity
  address: 244
  size: 4
  access: RW
  area: RAM
  initial: null
  min: 0
  max: null
  unit: rpm
  scale: 0.01
  signed: false
  limited_by: Velocity Limit
  description: Top speed of the motion profile (hybrid item)
- name: Profile Acceleration Time
  address: 248
  size: 4
  access: RW
  area: RAM
  initial: 400
  min: 0
  max: 262144
  unit: ms
  scale: 0.2
  signed: false
  description: Acceleration time for time-based profiles (hybrid item)
- name: Profile Time
  address: 252
  size: 4
  access: RW
  area: RAM
  initial: 800
  min: 0
  max: 524288
  unit: ms
  scale: 0.2
  signed: false
  description: Total move time for time-based profiles (hybrid item)
- name: Indirect Address
  address: 256
  size: 2
  count: 128
  first: 1
  access: RW
  area: EEPROM
  initial: null
  min: 0
  max: 919
  unit: null
  scale: null
  signed: false
  description: Target address mirrored by the matching Indirect Data byte
- name: Torque Enable
  address: 512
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
- name: LED
  address: 513
  size: 1
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 1
  unit: null
  scale: null
  signed: false
  description: Status LED on/off
- name: PWM Offset
  address: 516
  size: 2
  access: RW
  area: RAM
  initial: 0
  min: null
  max: null
  unit: '%'
  scale: 0.1
  signed: true
  limited_by: PWM Limit
  description: Offset added to the PWM output
- name: Current Offset
  address: 518
  size: 2
  access: RW
  area: RAM
  initial: 0
  min: null
  max: null
  unit: A
  scale: 0.01
  signed: true
  limited_by: Current Limit
  description: Offset added to the current command
- name: Velocity Offset
  address: 520
  size: 4
  access: RW
  area: RAM
  initial: 0
  min: null
  max: null
  unit: rpm
  scale: 0.01
  signed: true
  limited_by: Velocity Limit
  description: Offset added to the velocity command
- name: Goal PWM
  address: 524
  size: 2
  access: RW
  area: RAM
  initial: 0
  min: null
  max: null
  unit: '%'
  scale: 0.1
  signed: true
  limited_by: PWM Limit
  description: Target PWM duty
- name: Goal Current
  address: 526
  size: 2
  access: RW
  area: RAM
  initial: 0
  min: null
  max: null
  unit: A
  scale: 0.01
  signed: true
  limited_by: Current Limit
  description: Target current
- name: Goal Velocity
  address: 528
  size: 4
  access: RW
  area: RAM
  initial: 0
  min: null
  max: null
  unit: rpm
  scale: 0.01
  signed: true
  limited_by: Velocity Limit
  description: Target speed in velocity mode
- name: Goal Position
  address: 532
  size: 4
  access: RW
  area: RAM
  initial: 0
  min: null
  max: null
  unit: deg
  scale: 0.0006866455078
  signed: true
  limited_by: Max Position Limit
  description: Target position (multi-turn)
- name: Moving Status
  address: 541
  size: 1
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: Motion state bits
- name: Realtime Tick
  address: 542
  size: 2
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: ms
  scale: 1
  signed: false
  description: Free-running millisecond counter
- name: Present PWM
  address: 544
  size: 2
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: '%'
  scale: 0.1
  signed: true
  description: PWM duty currently applied
- name: Present Current
  address: 546
  size: 2
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: A
  scale: 0.01
  signed: true
  description: Measured motor current
- name: Present Velocity
  address: 548
  size: 4
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: rpm
  scale: 0.01
  signed: true
  description: Measured speed
- name: Present Position
  address: 552
  size: 4
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: deg
  scale: 0.0006866455078
  signed: true
  description: Measured multi-turn position
- name: Position Trajectory
  address: 560
  size: 4
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: deg
  scale: 0.0006866455078
  signed: true
  description: Position set-point from the profile generator
- name: Velocity Trajectory
  address: 564
  size: 4
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: null
  scale: null
  signed: true
  description: Speed set-point from the profile generator (pulse/s)
- name: Present Input Voltage
  address: 568
  size: 2
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: V
  scale: 0.01
  signed: false
  description: Measured supply voltage
- name: Present Inverter Temperature
  address: 570
  size: 1
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: degC
  scale: 1
  signed: false
  description: Measured drive electronics temperature
- name: Present Motor Temperature
  address: 571
  size: 1
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: degC
  scale: 1
  signed: false
  description: Measured motor temperature
- name: Indirect Data
  address: 634
  size: 1
  count: 128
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
- name: Backup Ready
  address: 919
  size: 1
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: 1 when a backup is stored
models:
- name: YM070-210-M001-RH
  number: 4000
  overrides:
    Model Number: {initial: 4000}
    In-Position Threshold: {initial: 1000}
    Moving Threshold: {initial: 1000}
    Motor Temperature Limit: {initial: 80}
    Current Limit: {initial: 2080, max: 2080}
    Acceleration Limit: {initial: 44000, max: 38520000}
    Velocity Limit: {initial: 550000, max: 642200}
    Electronic GearRatio Numerator: {initial: 1, max: 2147483647}
    Brake Delay: {initial: 0, max: 65535}
    Goal Update Delay: {initial: 0, max: 65535}
    Normal Excitation Voltage: {initial: 0}
    Overexcitation Time: {initial: 0}
    Velocity I Gain: {initial: 2446559}
    Velocity P Gain: {initial: 24778}
    Position D Gain: {initial: 9090}
    Profile Acceleration: {initial: 44000}
    Profile Velocity: {initial: 550000}
    Safe Stop Time: {min: 1}
    Present Velocity LPF Frequency: {max: 65535}
    Goal Current LPF Frequency: {max: 65535}
    Electronic GearRatio Denominator: {max: 2147483647}
    Indirect Address: {max: 32767}
  omit: []
  notes: 'Older-format page revision (sizes there partly wrong, see file notes); per-model values taken from it.
    Acceleration Limit max: table 38,520,000, description 38,748,000 (table used).'
- name: YM070-210-B001-RH
  number: 4010
  overrides:
    Model Number: {initial: 4010}
    In-Position Threshold: {initial: 1000}
    Moving Threshold: {initial: 1000}
    Motor Temperature Limit: {initial: 80}
    Current Limit: {initial: 2080, max: 2080}
    Acceleration Limit: {initial: 44000, max: 38520000}
    Velocity Limit: {initial: 550000, max: 642200}
    Electronic GearRatio Numerator: {initial: 1}
    Brake Delay: {initial: 20}
    Goal Update Delay: {initial: 200}
    Normal Excitation Voltage: {initial: 30}
    Overexcitation Time: {initial: 200}
    Velocity I Gain: {initial: 2585331}
    Velocity P Gain: {initial: 26184}
    Position D Gain: {initial: 9090}
    Profile Acceleration: {initial: 44000}
    Profile Velocity: {initial: 550000}
  omit: []
  notes: null
- name: YM070-210-R051-RH
  number: 4020
  overrides:
    Model Number: {initial: 4020}
    In-Position Threshold: {initial: 19}
    Moving Threshold: {initial: 19}
    Motor Temperature Limit: {initial: 60}
    Current Limit: {initial: 2080, max: 2080}
    Acceleration Limit: {initial: 313, max: 755294}
    Velocity Limit: {initial: 3921, max: 12592}
    Electronic GearRatio Numerator: {initial: 51, max: 2147483647}
    Brake Delay: {initial: 0}
    Goal Update Delay: {initial: 0}
    Normal Excitation Voltage: {initial: 0}
    Overexcitation Time: {initial: 0}
    Velocity I Gain: {initial: 2446559}
    Velocity P Gain: {initial: 24778}
    Position D Gain: {initial: 9090}
    Profile Acceleration: {initial: 313}
    Profile Velocity: {initial: 3921}
    Electronic GearRatio Denominator: {max: 2147483647}
  omit: []
  notes: Older-format page revision (sizes there partly wrong, see file notes); per-model values taken from it.
- name: YM070-210-R099-RH
  number: 4030
  overrides:
    Model Number: {initial: 4030}
    In-Position Threshold: {initial: 10}
    Moving Threshold: {initial: 10}
    Motor Temperature Limit: {initial: 60}
    Current Limit: {initial: 2080, max: 2080}
    Acceleration Limit: {initial: 161, max: 389090}
    Velocity Limit: {initial: 2020, max: 6486}
    Electronic GearRatio Numerator: {initial: 99}
    Brake Delay: {initial: 0}
    Goal Update Delay: {initial: 0}
    Normal Excitation Voltage: {initial: 0}
    Overexcitation Time: {initial: 0}
    Velocity I Gain: {initial: 2446559}
    Velocity P Gain: {initial: 24778}
    Position D Gain: {initial: 9090}
    Profile Acceleration: {initial: 161}
    Profile Velocity: {initial: 2020}
  omit: []
  notes: Older-format page revision (sizes there partly wrong, see file notes); per-model values taken from it.
- name: YM070-210-A051-RH
  number: 4040
  overrides:
    Model Number: {initial: 4040}
    In-Position Threshold: {initial: 19}
    Moving Threshold: {initial: 19}
    Motor Temperature Limit: {initial: 60}
    Current Limit: {initial: 2080, max: 2080}
    Acceleration Limit: {initial: 313, max: 755294}
    Velocity Limit: {initial: 3921, max: 12592}
    Electronic GearRatio Numerator: {initial: 51}
    Brake Delay: {initial: 20}
    Goal Update Delay: {initial: 200}
    Normal Excitation Voltage: {initial: 30}
    Overexcitation Time: {initial: 200}
    Velocity I Gain: {initial: 2585331}
    Velocity P Gain: {initial: 26184}
    Position D Gain: {initial: 9090}
    Profile Acceleration: {initial: 313}
    Profile Velocity: {initial: 3921}
  omit: []
  notes: null
- name: YM070-210-A099-RH
  number: 4050
  overrides:
    Model Number: {initial: 4050}
    In-Position Threshold: {initial: 10}
    Moving Threshold: {initial: 10}
    Motor Temperature Limit: {initial: 60}
    Current Limit: {initial: 2080, max: 2080}
    Acceleration Limit: {initial: 161, max: 389090}
    Velocity Limit: {initial: 2020, max: 6486}
    Electronic GearRatio Numerator: {initial: 99}
    Brake Delay: {initial: 20}
    Goal Update Delay: {initial: 200}
    Normal Excitation Voltage: {initial: 30}
    Overexcitation Time: {initial: 200}
    Velocity I Gain: {initial: 2446559}
    Velocity P Gain: {initial: 24778}
    Position D Gain: {initial: 9090}
    Profile Acceleration: {initial: 161}
    Profile Velocity: {initial: 2020}
  omit: []
  notes: Older-format page revision (sizes there partly wrong, see file notes); per-model values taken from it.
- name: YM080-230-M001-RH
  number: 4120
  overrides:
    Model Number: {initial: 4120}
    In-Position Threshold: {initial: 1000}
    Moving Threshold: {initial: 1000}
    Motor Temperature Limit: {initial: 80}
    Current Limit: {initial: 2080, max: 2080}
    Acceleration Limit: {initial: 24800, max: 21336000}
    Velocity Limit: {initial: 310000, max: 355600}
    Electronic GearRatio Numerator: {initial: 1, max: 2147483647}
    Brake Delay: {initial: 0, max: 65535}
    Goal Update Delay: {initial: 0, max: 65535}
    Normal Excitation Voltage: {initial: 0}
    Overexcitation Time: {initial: 0}
    Velocity I Gain: {initial: 2446559}
    Velocity P Gain: {initial: 24778}
    Position D Gain: {initial: 9090}
    Profile Acceleration: {initial: 24800}
    Profile Velocity: {initial: 310000}
    Safe Stop Time: {min: 1}
    Present Velocity LPF Frequency: {max: 65535}
    Goal Current LPF Frequency: {max: 65535}
    Electronic GearRatio Denominator: {max: 2147483647}
    Indirect Address: {max: 32767}
  omit: []
  notes: Older-format page revision (sizes there partly wrong, see file notes); per-model values taken from it.
    Current Limit 2,080 here vs 2,240 on the newer B001/A099 pages of the same size class.
- name: YM080-230-B001-RH
  number: 4130
  overrides:
    Model Number: {initial: 4130}
    In-Position Threshold: {initial: 1000}
    Moving Threshold: {initial: 1000}
    Motor Temperature Limit: {initial: 80}
    Current Limit: {initial: 2240, max: 2240}
    Acceleration Limit: {initial: 24800, max: 21336000}
    Velocity Limit: {initial: 310000, max: 355600}
    Electronic GearRatio Numerator: {initial: 1}
    Brake Delay: {initial: 20}
    Goal Update Delay: {initial: 200}
    Normal Excitation Voltage: {initial: 30}
    Overexcitation Time: {initial: 200}
    Velocity I Gain: {initial: 5765630}
    Velocity P Gain: {initial: 51387}
    Position D Gain: {initial: 8000}
    Profile Acceleration: {initial: 24800}
    Profile Velocity: {initial: 310000}
  omit: []
  notes: null
- name: YM080-230-R051-RH
  number: 4140
  overrides:
    Model Number: {initial: 4140}
    In-Position Threshold: {initial: 19}
    Moving Threshold: {initial: 19}
    Motor Temperature Limit: {initial: 60}
    Current Limit: {initial: 2080, max: 2080}
    Acceleration Limit: {initial: 313, max: 418352}
    Velocity Limit: {initial: 3921, max: 6972}
    Electronic GearRatio Numerator: {initial: 51, max: 2147483647}
    Brake Delay: {initial: 0}
    Goal Update Delay: {initial: 0}
    Normal Excitation Voltage: {initial: 0}
    Overexcitation Time: {initial: 0}
    Velocity I Gain: {initial: 2446559}
    Velocity P Gain: {initial: 24778}
    Position D Gain: {initial: 9090}
    Profile Acceleration: {initial: 313}
    Profile Velocity: {initial: 3921}
    Electronic GearRatio Denominator: {max: 2147483647}
  omit: []
  notes: Older-format page revision (sizes there partly wrong, see file notes); per-model values taken from it.
- name: YM080-230-R099-RH
  number: 4150
  overrides:
    Model Number: {initial: 4150}
    In-Position Threshold: {initial: 10}
    Moving Threshold: {initial: 10}
    Motor Temperature Limit: {initial: 60}
    Current Limit: {initial: 2080, max: 2080}
    Acceleration Limit: {initial: 161, max: 215515}
    Velocity Limit: {initial: 2020, max: 3591}
    Electronic GearRatio Numerator: {initial: 99}
    Brake Delay: {initial: 0}
    Goal Update Delay: {initial: 0}
    Normal Excitation Voltage: {initial: 0}
    Overexcitation Time: {initial: 0}
    Velocity I Gain: {initial: 2446559}
    Velocity P Gain: {initial: 24778}
    Position D Gain: {initial: 9090}
    Profile Acceleration: {initial: 161}
    Profile Velocity: {initial: 2020}
  omit: []
  notes: Table gives Acceleration Limit 0~215,515 and Velocity Limit 0~3,591; the description section repeats the
    R051 figures (418,352 / 6,972). Table used.
- name: YM080-230-A051-RH
  number: 4160
  overrides:
    Model Number: {initial: 4160}
    In-Position Threshold: {initial: 19}
    Moving Threshold: {initial: 19}
    Motor Temperature Limit: {initial: 60}
    Current Limit: {initial: 2080, max: 2080}
    Acceleration Limit: {initial: 313, max: 418352}
    Velocity Limit: {initial: 3921, max: 6972}
    Electronic GearRatio Numerator: {initial: 51}
    Brake Delay: {initial: 20}
    Goal Update Delay: {initial: 200}
    Normal Excitation Voltage: {initial: 30}
    Overexcitation Time: {initial: 200}
    Velocity I Gain: {initial: 2446559}
    Velocity P Gain: {initial: 24778}
    Position D Gain: {initial: 9090}
    Profile Acceleration: {initial: 313}
    Profile Velocity: {initial: 3921}
  omit: []
  notes: Older-format page revision (sizes there partly wrong, see file notes); per-model values taken from it.
- name: YM080-230-A099-RH
  number: 4170
  overrides:
    Model Number: {initial: 4170}
    In-Position Threshold: {initial: 10}
    Moving Threshold: {initial: 10}
    Motor Temperature Limit: {initial: 60}
    Current Limit: {initial: 2240, max: 2240}
    Acceleration Limit: {initial: 161, max: 215515}
    Velocity Limit: {initial: 2020, max: 3591}
    Electronic GearRatio Numerator: {initial: 99}
    Brake Delay: {initial: 20}
    Goal Update Delay: {initial: 200}
    Normal Excitation Voltage: {initial: 30}
    Overexcitation Time: {initial: 200}
    Velocity I Gain: {initial: 5765630}
    Velocity P Gain: {initial: 51387}
    Position D Gain: {initial: 8000}
    Profile Acceleration: {initial: 161}
    Profile Velocity: {initial: 2020}
  omit: []
  notes: null
notes:
- 'No Hardware Error Status item: DYNAMIXEL-Y reports one Error Code (153) plus a 16-entry history; codes: 1 over
  voltage, 2 low voltage, 3 inverter overheat, 4 motor overheat, 5 overload, 7 inverter, 9 battery warning, 10 battery,
  11 magnet, 12 multi-turn, 13 encoder, 14 hall sensor, 15 calibration, 17 following, 18 bus watchdog, 19 over speed,
  20 position limit reached.'
- Baud table is codes 0..9 (9,600 .. 10.5M, incl. 6M at 8), as on DYNAMIXEL-P; the e-manual gives 4.5M as 4,421,053
  actual bps.
- 'Sizes: older-format pages (070 M001/R051/R099, 080 M001/R051 and parts of 070 A099/080 A051) list Bus Watchdog
  1, Position Limit Threshold 1, In-Position/Following Error Threshold 1, Inverter Temperature Limit 4, Motor Temperature
  Limit 2, Min Voltage Limit 4, Velocity Offset 2, Goal PWM/Goal Current 4. Those would overlap neighbours; the
  newer-format pages (070 B001/A051, 080 B001/R099/A099) and the SDK give 2/2/4/4/1/1/2/4/2/2, which we use.'
- 'Overexcitation Time: older pages put it at 102 (overlaps Electronic GearRatio Denominator); their own section
  heading and the SDK say 112. We use 112.'
- 'Indirect Address 127: older pages say 509; 256 + 2*126 = 508 (newer pages, SDK). We use 508.'
- 170 is "Hybrid Save" in the SDK and newer pages, "Gain Save" in older pages; we use Hybrid Save.
- 'Area "Hybrid" (gains and profile items, 212..252) is not in our schema: recorded as RAM (writable with torque
  on); Hybrid Save stores them.'
- 'Position scale: 524,288 pulse/rev (2^19), i.e. 0.0006866 deg per pulse, matching the SDK (262,144 = pi rad).
  The Goal Position include prints 0.006866 deg, off by a factor of ten; treated as a typo. The scale assumes the
  default Electronic Gear Ratio of the model.'
- 'PWM Offset: the offset include says 0.01 V per step, the tables 0.1 %; tables used.'
- 'Model Number: each page also lists a Modbus model number (DYNAMIXEL value + 1, e.g. 4151); only the DYNAMIXEL
  2.0 value is recorded.'
- 'Secondary(Shadow) ID: pages give range 0~252 with default 255 (= off); max recorded as 255.'
- Moving Threshold unit is 5 pulse/ms and Velocity Trajectory is pulse/s; neither is in our unit list, left raw.
  LPF frequencies are 0.1 Hz steps, left raw.
- 'Indirect Address range: 0~919 on most newer pages, 8~919 on YM070-210-B001, 0~32,767 on the M001 pages (kept
  there as a model override); base uses 0~919.'
- 'Homing Offset / position limits: some pages print the minimum as -2,147,483,647; we use -2,147,483,648.'
- SDK aliases Indirect Address Write/Read (256/384) and Indirect Data Write/Read (634/698) are copies 1 and 65 of
  the 128-entry blocks.
