"""Remote benches: dxl through a real ser2net (RFC 2217), and the helpers that start the processes."""
