# The demo (scripts/demo.sh): the three devices at once on the built-in synthetic camera, each
# its own graph, publishing on DDS. The sources are paced like live cameras and loop. The
# laser's scene (laser-clicks) dwells on the presentation's "play" button and blinks on "next":
# the tracker's dwell and blink clicks (docs/device.md) select them in the viewer.
status_interval: 1.0
devices:
  - mode: mouse6d
    source: synthetic:mouse6d-lissajous?loop=1&fps=30
    device_id: mouse6d
  - mode: mouse4d
    source: synthetic:mouse4d-grid?loop=1&fps=30
    device_id: mouse4d
  - mode: laser
    source: synthetic:laser-clicks?loop=1&fps=30
    device_id: laser
    screen: 1024x768
