"""The simulator. pyserial imports this package to find the ``sim://`` handler,
so it holds only ``register()``; the pieces live in servo.py, world.py,
protocol_sim.py and pty.py."""


def register() -> None:
    """Let ``serial.serial_for_url`` open ``sim://`` URLs (idempotent)."""
    import serial

    if "dxlcli.sim" not in serial.protocol_handler_packages:
        serial.protocol_handler_packages.append("dxlcli.sim")
