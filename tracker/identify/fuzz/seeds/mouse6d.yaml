name: my-mouse
units: mm
leds:
  - {name: L2, x: -40, y: -30, role: corner}
  - {name: L3, x: 40, y: -30, role: corner}
  - {name: L4, x: 40, y: 30, role: corner}
  - {name: L5, x: -40, y: 30, role: corner}
  - {name: L1, x: -25, y: -18, role: identification}
  - {name: Lt, x: 18, y: 0, role: trigger}
