# A 4-DOF device file (--device): two LEDs 100 mm apart, LED B marked (brighter and larger than
# A), so that roll covers (-180, 180] (thesis 4.5.6) instead of (-90, 90].
# cue: area compares the spots' sizes. A brighter LED saturates at ordinary exposures (255 DN):
# its peak is then capped and no longer differs from the other's by the 1.3x the estimator
# asks, while its spot above the threshold keeps growing. On vg-synth --mark-b frames at 1 m
# the peaks read 255 and 209 (1.22x: peak tracks 1 of 10 frames), the areas 29 and 14 px
# (area tracks 10 of 10, and 75 of 75 of mouse4d-grid). Use cue: peak only with an exposure
# that keeps the marked LED below 255 DN.
baseline_mm: 100
marked: B          # none | A | B
cue: area          # area (larger spot) | peak (brighter; needs the marked LED unsaturated)
led_diameter_mm: 5 # 0 = unknown; when known, the spot size gives a second depth estimate
