# X430 control table (current-sensing X430 models). Facts from the ROBOTIS
# e-manual and DynamixelSDK; see sources and notes. Descriptions are our own.
family: X430
protocol: 2
sources:
- e-manual docs/en/dxl/x/xm430-w210.md (commit 028a13d2)
- e-manual docs/en/dxl/x/xm430-w350.md (commits 08551725, 07fe860b)
- e-manual docs/en/dxl/x/xh430-w210.md (commit 028a13d2)
- e-manual docs/en/dxl/x/xh430-w350.md (commit 028a13d2)
- e-manual docs/en/dxl/x/xh430-v210.md (commits b6bee155, 00fc3614)
- e-manual docs/en/dxl/x/xh430-v350.md (commit 6058d277)
- e-manual docs/en/dxl/x/xd430-t210.md (commit 036d44f4)
- e-manual docs/en/dxl/x/xd430-t350.md (commits 1a5ff326, a75ff4a3)
- e-manual docs/en/dxl/x/xw430-t200.md (commits 0ac03bcb, 0e36e60d)
- e-manual docs/en/dxl/x/xw430-t333.md (commit 12b303b4)
- e-manual _includes/en/dxl/control_table_baudrate_2.md, control_table_opmode_six_2.md, control_table_shutdown.md,
  control_table_drivemode.md
- DynamixelSDK control_table/xm430_w210.model, xm430_w350.model, xh430_w210.model, xh430_w350.model, xh430_v210.model,
  xh430_v350.model, xd430_t210.model, xd430_t350.model, xw430_t200.model, xw430_t333.model, dynamixel.model
baud_rates:
  0: 9600
  1: 57600
  2: 115200
  3: 1000000
  4: 2000000
  5: 3000000
  6: 4000000
  7: 4500000
operating_modes:
  0: Current Control
  1: Velocity Control
  3: Position Control
  4: Extended Position Control
  5: Current-based Position Control
  16: PWM Control
hardware_error_bits:
  0: Input Voltage Error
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
  description: Model number of the device (set per model)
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
  description: Installed firmware version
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
  description: Bus ID of the device
- name: Baud Rate
  address: 8
  size: 1
  access: RW
  area: EEPROM
  initial: 1
  min: 0
  max: 7
  unit: null
  scale: null
  signed: false
  description: Serial speed code, see baud_rates
- name: Return Delay Time
  address: 9
  size: 1
  access: RW
  area: EEPROM
  initial: 250
  min: 0
  max: 254
  unit: us
  scale: 2
  signed: false
  description: Wait before sending a status packet
- name: Drive Mode
  address: 10
  size: 1
  access: RW
  area: EEPROM
  initial: 0
  min: 0
  max: 13
  unit: null
  scale: null
  signed: false
  description: 'Bit flags: direction, profile type, torque-on-goal'
- name: Operating Mode
  address: 11
  size: 1
  access: RW
  area: EEPROM
  initial: 3
  min: 0
  max: 16
  unit: null
  scale: null
  signed: false
  description: Control mode, see operating_modes
- name: Secondary(Shadow) ID
  address: 12
  size: 1
  access: RW
  area: EEPROM
  initial: 255
  min: 0
  max: 255
  unit: null
  scale: null
  signed: false
  description: Extra shared ID; above 252 means off
- name: Protocol Type
  address: 13
  size: 1
  access: RW
  area: EEPROM
  initial: 2
  min: 1
  max: 2
  unit: null
  scale: null
  signed: false
  description: Protocol 1.0 or 2.0 selector
- name: Homing Offset
  address: 20
  size: 4
  access: RW
  area: EEPROM
  initial: 0
  min: -1044479
  max: 1044479
  unit: deg
  scale: 0.088
  signed: true
  description: Offset added to the present position
- name: Moving Threshold
  address: 24
  size: 4
  access: RW
  area: EEPROM
  initial: 10
  min: 0
  max: 1023
  unit: rpm
  scale: 0.229
  signed: false
  description: Speed above which the device counts as moving
- name: Temperature Limit
  address: 31
  size: 1
  access: RW
  area: EEPROM
  initial: 80
  min: 0
  max: 100
  unit: degC
  scale: 1
  signed: false
  description: Overheat threshold
- name: Max Voltage Limit
  address: 32
  size: 2
  access: RW
  area: EEPROM
  initial: 160
  min: 95
  max: 160
  unit: V
  scale: 0.1
  signed: false
  description: Upper input voltage bound
- name: Min Voltage Limit
  address: 34
  size: 2
  access: RW
  area: EEPROM
  initial: 95
  min: 95
  max: 160
  unit: V
  scale: 0.1
  signed: false
  description: Lower input voltage bound
- name: PWM Limit
  address: 36
  size: 2
  access: RW
  area: EEPROM
  initial: 885
  min: 0
  max: 885
  unit: '%'
  scale: 0.113
  signed: false
  description: Ceiling for PWM output
- name: Current Limit
  address: 38
  size: 2
  access: RW
  area: EEPROM
  initial: null
  min: 0
  max: null
  unit: mA
  scale: 2.69
  signed: false
  description: Ceiling for current (set per model)
- name: Velocity Limit
  address: 44
  size: 4
  access: RW
  area: EEPROM
  initial: null
  min: 0
  max: 1023
  unit: rpm
  scale: 0.229
  signed: false
  description: Ceiling for commanded speed
- name: Max Position Limit
  address: 48
  size: 4
  access: RW
  area: EEPROM
  initial: 4095
  min: 0
  max: 4095
  unit: deg
  scale: 0.088
  signed: false
  description: Upper goal bound in single-turn position mode
- name: Min Position Limit
  address: 52
  size: 4
  access: RW
  area: EEPROM
  initial: 0
  min: 0
  max: 4095
  unit: deg
  scale: 0.088
  signed: false
  description: Lower goal bound in single-turn position mode
- name: Startup Configuration
  address: 60
  size: 1
  access: RW
  area: EEPROM
  initial: 0
  min: 0
  max: 3
  unit: null
  scale: null
  signed: false
  description: 'Boot flags: torque on at start, restore RAM backup'
- name: Shutdown
  address: 63
  size: 1
  access: RW
  area: EEPROM
  initial: 52
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: Error bits that switch torque off
- name: Torque Enable
  address: 64
  size: 1
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 1
  unit: null
  scale: null
  signed: false
  description: Motor output on/off; locks EEPROM when on
- name: LED
  address: 65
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
- name: Status Return Level
  address: 68
  size: 1
  access: RW
  area: RAM
  initial: 2
  min: 0
  max: 2
  unit: null
  scale: null
  signed: false
  description: Which instructions get a status reply
- name: Registered Instruction
  address: 69
  size: 1
  access: R
  area: RAM
  initial: 0
  min: 0
  max: 1
  unit: null
  scale: null
  signed: false
  description: Set while a REG_WRITE is pending
- name: Hardware Error Status
  address: 70
  size: 1
  access: R
  area: RAM
  initial: 0
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: Active hardware error bits
- name: Velocity I Gain
  address: 76
  size: 2
  access: RW
  area: RAM
  initial: 1920
  min: 0
  max: 16383
  unit: null
  scale: null
  signed: false
  description: Integral gain of the speed loop
- name: Velocity P Gain
  address: 78
  size: 2
  access: RW
  area: RAM
  initial: 100
  min: 0
  max: 16383
  unit: null
  scale: null
  signed: false
  description: Proportional gain of the speed loop
- name: Position D Gain
  address: 80
  size: 2
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 16383
  unit: null
  scale: null
  signed: false
  description: Derivative gain of the position loop
- name: Position I Gain
  address: 82
  size: 2
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 16383
  unit: null
  scale: null
  signed: false
  description: Integral gain of the position loop
- name: Position P Gain
  address: 84
  size: 2
  access: RW
  area: RAM
  initial: 800
  min: 0
  max: 16383
  unit: null
  scale: null
  signed: false
  description: Proportional gain of the position loop
- name: Feedforward 2nd Gain
  address: 88
  size: 2
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 16383
  unit: null
  scale: null
  signed: false
  description: Acceleration feedforward gain
- name: Feedforward 1st Gain
  address: 90
  size: 2
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 16383
  unit: null
  scale: null
  signed: false
  description: Velocity feedforward gain
- name: Bus Watchdog
  address: 98
  size: 1
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 127
  unit: ms
  scale: 20
  signed: false
  description: Bus silence timeout that stops the motor; 0 disables
- name: Goal PWM
  address: 100
  size: 2
  access: RW
  area: RAM
  initial: null
  min: -885
  max: 885
  unit: '%'
  scale: 0.113
  signed: true
  limited_by: PWM Limit
  description: Target PWM output
- name: Goal Current
  address: 102
  size: 2
  access: RW
  area: RAM
  initial: null
  min: null
  max: null
  unit: mA
  scale: 2.69
  signed: true
  limited_by: Current Limit
  description: Target current
- name: Goal Velocity
  address: 104
  size: 4
  access: RW
  area: RAM
  initial: null
  min: -1023
  max: 1023
  unit: rpm
  scale: 0.229
  signed: true
  limited_by: Velocity Limit
  description: Target speed
- name: Profile Acceleration
  address: 108
  size: 4
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 32767
  unit: rev/min^2
  scale: 214.577
  signed: false
  description: Profile acceleration (ms when the time-based profile is set)
- name: Profile Velocity
  address: 112
  size: 4
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 32767
  unit: rpm
  scale: 0.229
  signed: false
  description: Profile top speed (ms when the time-based profile is set)
- name: Goal Position
  address: 116
  size: 4
  access: RW
  area: RAM
  initial: null
  min: -1048575
  max: 1048575
  unit: deg
  scale: 0.088
  signed: true
  limited_by: Max Position Limit
  description: Target position
- name: Realtime Tick
  address: 120
  size: 2
  access: R
  area: RAM
  initial: null
  min: 0
  max: 32767
  unit: ms
  scale: 1
  signed: false
  description: Free-running millisecond counter
- name: Moving
  address: 122
  size: 1
  access: R
  area: RAM
  initial: 0
  min: 0
  max: 1
  unit: null
  scale: null
  signed: false
  description: 1 while the device is moving
- name: Moving Status
  address: 123
  size: 1
  access: R
  area: RAM
  initial: 0
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: Detailed motion and profile flags
- name: Present PWM
  address: 124
  size: 2
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: '%'
  scale: 0.113
  signed: true
  description: Measured PWM output
- name: Present Current
  address: 126
  size: 2
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: mA
  scale: 2.69
  signed: true
  description: Measured current
- name: Present Velocity
  address: 128
  size: 4
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: rpm
  scale: 0.229
  signed: true
  description: Measured speed
- name: Present Position
  address: 132
  size: 4
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: deg
  scale: 0.088
  signed: true
  description: Measured position
- name: Velocity Trajectory
  address: 136
  size: 4
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: rpm
  scale: 0.229
  signed: true
  description: Speed set-point from the profile
- name: Position Trajectory
  address: 140
  size: 4
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: deg
  scale: 0.088
  signed: true
  description: Position set-point from the profile
- name: Present Input Voltage
  address: 144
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
  address: 146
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
- name: Backup Ready
  address: 147
  size: 1
  access: R
  area: RAM
  initial: null
  min: 0
  max: 1
  unit: null
  scale: null
  signed: false
  description: 1 when a control-table backup is stored
- name: Indirect Address
  address: 168
  size: 2
  count: 28
  first: 1
  access: RW
  area: RAM
  initial: null
  min: 64
  max: 661
  unit: null
  scale: null
  signed: false
  description: Address mirrored into Indirect Data of the same number
- name: Indirect Data
  address: 224
  size: 1
  count: 28
  first: 1
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 255
  unit: null
  scale: null
  signed: false
  description: Byte at the address held in Indirect Address of the same number
- name: Indirect Address
  address: 578
  size: 2
  count: 28
  first: 29
  access: RW
  area: RAM
  initial: null
  min: 64
  max: 661
  unit: null
  scale: null
  signed: false
  description: Address mirrored into Indirect Data of the same number (Protocol 2.0 only)
- name: Indirect Data
  address: 634
  size: 1
  count: 28
  first: 29
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 255
  unit: null
  scale: null
  signed: false
  description: Byte at the address held in Indirect Address of the same number (Protocol 2.0 only)
models:
- name: XM430-W210
  number: 1030
  overrides:
    Model Number: {initial: 1030}
    Current Limit: {initial: 1193, max: 1193}
    Goal Current: {min: -1193, max: 1193}
    Velocity Limit: {initial: 330}
  omit: []
  notes: null
- name: XM430-W350
  number: 1020
  overrides:
    Model Number: {initial: 1020}
    Current Limit: {initial: 1193, max: 1193}
    Goal Current: {min: -1193, max: 1193}
    Velocity Limit: {initial: 200}
  omit: []
  notes: Newest stored page revision predates Startup Configuration/Backup Ready; kept from the sibling
    XM430-W210 page (same firmware line, v45+).
- name: XH430-W210
  number: 1010
  overrides:
    Model Number: {initial: 1010}
    Current Limit: {initial: 648, max: 648}
    Goal Current: {min: -648, max: 648}
    Velocity Limit: {initial: 210}
    Position P Gain: {initial: 900}
  omit: []
  notes: null
- name: XH430-W350
  number: 1000
  overrides:
    Model Number: {initial: 1000}
    Current Limit: {initial: 648, max: 648}
    Goal Current: {min: -648, max: 648}
    Velocity Limit: {initial: 130}
    Position P Gain: {initial: 900}
  omit: []
  notes: null
- name: XH430-V210
  number: 1050
  overrides:
    Model Number: {initial: 1050}
    Current Limit: {initial: 689, max: 689, scale: 1.34}
    Goal Current: {min: -689, max: 689, scale: 1.34}
    Present Current: {scale: 1.34}
    Velocity Limit: {initial: 380}
    Max Voltage Limit: {initial: 300, min: 110, max: 300}
    Min Voltage Limit: {initial: 110, min: 110, max: 300}
  omit: []
  notes: Only an older page revision is stored (lists Acceleration Limit, no Startup Configuration/Backup
    Ready); layout taken from the XH430 siblings. Velocity Limit 380 comes from that old revision and
    may be stale.
- name: XH430-V350
  number: 1040
  overrides:
    Model Number: {initial: 1040}
    Current Limit: {initial: 689, max: 689, scale: 1.34}
    Goal Current: {min: -689, max: 689, scale: 1.34}
    Present Current: {scale: 1.34}
    Velocity Limit: {initial: 135}
    Max Voltage Limit: {initial: 300, min: 110, max: 300}
    Min Voltage Limit: {initial: 110, min: 110, max: 300}
  omit: []
  notes: Stored page revision predates Startup Configuration/Backup Ready; kept from the sibling XH430
    pages.
- name: XD430-T210
  number: 1011
  overrides:
    Model Number: {initial: 1011}
    Current Limit: {initial: 648, max: 648}
    Goal Current: {min: -648, max: 648}
    Velocity Limit: {initial: 210}
    Position P Gain: {initial: 900}
  omit: []
  notes: null
- name: XD430-T350
  number: 1001
  overrides:
    Model Number: {initial: 1001}
    Current Limit: {initial: 648, max: 648}
    Goal Current: {min: -648, max: 648}
    Velocity Limit: {initial: 130}
    Position P Gain: {initial: 900}
  omit: []
  notes: e-manual page shows Model Number 1,000 (XH430-W350's number); SDK says 1001.
- name: XW430-T200
  number: 1280
  overrides:
    Model Number: {initial: 1280}
    Current Limit: {initial: 2047, max: 2047}
    Goal Current: {min: -2047, max: 2047}
    Velocity Limit: {initial: 235}
    Position P Gain: {initial: 900}
    Protocol Type: {initial: 1}
  omit:
  - LED
  notes: Waterproof; no LED. e-manual gives Protocol Type default 1.
- name: XW430-T333
  number: 1270
  overrides:
    Model Number: {initial: 1270}
    Current Limit: {initial: 2047, max: 2047}
    Goal Current: {min: -2047, max: 2047}
    Velocity Limit: {initial: 139}
    Position P Gain: {initial: 900}
    Protocol Type: {initial: 1}
  omit:
  - LED
  notes: Waterproof; no LED. e-manual gives Protocol Type default 1.
notes:
- 'Goal Position min/max are the widest range the e-manual gives (Extended Position Control, -1,048,575..1,048,575);
  in Position Control the firmware narrows it to Min/Max Position Limit (limited_by) and answers Data Limit Error.'
- 'Startup Configuration(60) and Backup Ready(147): on current e-manual pages (firmware v45+), absent
  from every SDK .model file; included.'
- 'Acceleration Limit(40, 4 bytes): listed only in old e-manual revisions, absent from current pages and
  from the SDK; left out.'
- 'Protocol Type(13): SDK and current pages say ''Protocol Type''; older revisions say ''Protocol Version''.
  Same register; we use Protocol Type.'
- 'Indirect blocks: SDK lists only Indirect Address/Data 1 plus ''Write''/''Read'' aliases at 168/224
  and 578/634; e-manual lists 1-28 at 168/224 and 29-56 at 578/634. We follow the e-manual (two blocks
  each).'
- 'XD430-T350 Model Number: e-manual 1,000 (both stored revisions, duplicate of XH430-W350), SDK 1001;
  chose 1001 (XD430-T210 is 1011 next to XH430-W210 1010).'
- 'XW430-T200 (1280): xw430_t200.model exists in the SDK but dynamixel.model has no 1280 line; e-manual
  gives 1,280.'
- 'XW430 LED(65): absent on e-manual pages and in SDK xw430 files; omitted for XW430 models.'
- 'Current unit: e-manual gives 2.69 mA for XM430, XH430-W, XD430 and XW430, and 1.34 mA only for XH430-V.
  SDK .model files carry no mA scale (raw).'
- Startup Configuration range is printed as '3' on most pages and '0 ~ 3' on XW430 pages; we use 0..3.
- 'Secondary(Shadow) ID: page range 0~252 with default 255; we allow 0..255 because values above 252 switch
  it off. Bus Watchdog: page range 1~127 with default 0; we allow 0 (disables).'
- 'Bus Watchdog unit: some revisions print 20 [usec]; current pages print 20 [msec]; chose ms.'
- XM430-W350 page revision 08551725 prints Min/Max Voltage Limit range 110~300 with defaults 95/160 (copied
  from the 24 V models); we use 95..160 as on the other 12 V X430 pages.
- 'Drive Mode max: pages say 0~1, 0~5 or 0~13 by revision; we use 13 (bits 0, 2, 3).'
- Goal Position range depends on the mode (position limits in single-turn mode); min/max left null, limited_by
  names Max Position Limit.
- Pages docs/en/dxl/x/xw430-t330.md (unlisted draft, Model Number copied from XW540-T260) not treated
  as a product.
