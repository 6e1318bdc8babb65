"""dxlcli: a command-line bench tool for ROBOTIS DYNAMIXEL servos (Protocol 2.0)."""

__version__ = "0.1.0"
