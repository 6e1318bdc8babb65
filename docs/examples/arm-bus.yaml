# A simulated 6-servo arm as it comes out of the box: every servo at the
# factory rate, some settings off. `dxl apply docs/examples/arm.yaml` fixes it.
servos:
  - {id: 1, model: XM540-W270}
  - {id: 2, model: XM540-W270}
  - {id: 3, model: XM430-W350}
  - {id: 4, model: XM430-W350}
  - {id: 5, model: XM430-W210}
  - {id: 6, model: XL430-W250, baud: 1000000}
