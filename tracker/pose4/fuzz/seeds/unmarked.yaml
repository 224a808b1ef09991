name: pair
baseline_mm: 80
marked: none
cue: peak
led_diameter_mm: 0
