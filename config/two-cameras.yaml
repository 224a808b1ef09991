# Two devices in one process, one camera each (each its own graph): a 6-DOF mouse and the laser
# pointer. Device flags on the command line are refused with several devices: set them here.
record: run.jsonl
devices:
  - mode: mouse6d
    source: v4l2:/dev/video0
    camera: camera-left.yaml
    device_id: left-hand
  - mode: laser
    source: v4l2:/dev/video2
    fov: 37
    screen: 1280x1024
    device_id: laser
