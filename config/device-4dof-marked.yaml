# A 4-DOF device file (--device): two LEDs 100 mm apart, LED B brighter than A, so that roll
# covers (-180, 180] (thesis 4.5.6) instead of (-90, 90].
baseline_mm: 100
marked: B          # none | A | B
cue: peak          # peak (brighter) | area (larger)
led_diameter_mm: 5 # 0 = unknown; when known, the spot size gives a second depth estimate
