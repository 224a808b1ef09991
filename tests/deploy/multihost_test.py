#!/usr/bin/env python3
"""Trackers and a subscriber on separate hosts, as in a VR room (docs/deploy.md).

The test makes its own network: a private network namespace (unshare -n) holding a bridge, and
one namespace per host joined to it by a veth pair, with addresses of 10.77.0.0/24 that exist
only inside it. Nothing can reach any other network. Each host runs its processes with the
configuration scripts/dds-room-config.sh writes for it (unicast peers, no multicast):

  host 1 (10.77.0.1): vg-tracker, 6-DOF mouse on the synthetic camera, device 'hand-a'
  host 2 (10.77.0.2): vg-tracker, 4-DOF mouse on the synthetic camera, device 'wand-b'
  host 1 also:         vg-tracker on camera cam1 of a two-camera rig (vg-synth --rig 2, 60
                      degrees apart), device 'hand', publishing its observations
                      (vg/observation6)
  host 4 (10.77.0.4): vg-tracker on the rig's camera cam0, device 'hand'
  host 5 (10.77.0.5): vg-fuse --rig, fusing 'hand' into 'hand-fused' (docs/fusion.md)
  host 3 (10.77.0.3): vg-echo, the subscriber (what a viewer receives), and with --viewer
                      vg-viewer off screen (Xvfb) with 'hand-fused' manipulating and 'wand-b'
                      navigating a scene

The rig's trackers run the synthetic source's rig cameras (synthetic:NAME?rig=RIG&camera=camK,
docs/synth.md): separate processes on separate hosts that see one device pose at one stamp.

Host 1's link is cut for a few seconds, then restored. Checked: both devices' poses reach host
3; the loss of 'hand-a' is reported by host 3 within the 500 ms liveliness lease of its pose
writer (plus the reader's own wake-up) of the last sample it received; 'wand-b' keeps arriving
during the cut; after the link is back, 'hand-a' returns within the discovery period, and no
pose is received from it while the link is down. The fusion: 'hand-fused' reaches host 3 from
host 5 fused from both cameras; cam1 leaves the fusion (vg-fuse's stderr) within the lease of
its last observation, 'hand-fused' keeps arriving during the cut fused from cam0 alone (its
vg/status 'cameras cam0'), and after the restore cam1 joins again ('cameras cam0+cam1'). cam0
is the camera kept: on this path its tracker loses the device in 1 frame of 600 at 60 degrees,
cam1's in 66 (one span of 1.2 s).

With --secure, the room is made by scripts/dds-room-security.sh and every machine's
configuration enables DDS Security with its identity (tracker-a, wand-b: trackers; wall: a
viewer; cam0, cam1: trackers; fuse: the fusion node, which may write vg/pose6). Besides the
checks above, three participants that must move nothing:
  - 'anon' on host 1: a tracker without an identity (the plain room configuration);
  - 'stranger' on host 1: a tracker whose identity comes from another room's CA;
  - 'intruder' on host 2: a tracker run with a viewer's identity, which may not write poses: its
    tracker must refuse to start, naming DDS Security.
None of their samples may reach host 3, and the legitimate trackers still do.

Both modes print the median and 90th percentile of capture -> received on host 3 (one kernel,
so one monotonic clock for every namespace). --latency is the benchmark of what security costs:
no cut and no intruders, the plain room then the secured one in the same run, the same two
trackers and subscriber, both figures printed.

Exit 77 (CTest: skipped) with the reason when this machine cannot make namespaces (not root,
no unshare/nsenter/ip, no veth in the kernel).
"""
import argparse
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

SKIP = 77
SUBNET = "10.77.0"
LEASE_S = 0.5  # kStreamLivelinessLease of the pose writers (docs/dds.md)
# Every process but the viewer is stopped by SIGINT once the scenario is over (so that its run
# does not depend on how long the others took to start); --duration only caps it.
MAX_RUN_S = "40"
RIG_FPS = {"cam0": 60, "cam1": 50}  # unsynchronised cameras: their stamps never line up
CUT, KEPT = "cam1", "cam0"  # the rig camera on host 1 (whose link is cut), the one on host 4
# Each host's neighbour (ARP) queue, as docs/deploy.md has a tracker's machine set it: at most
# this many bytes of packets wait for an address that does not resolve, so that while a link is
# down the kernel drops them instead of filling the sender's socket buffer (212992 bytes by
# default), where they would block the tracker's DDS write until ARP gives up (about 3 s).
UNRES_QLEN_BYTES = 16384


def skip(reason):
    print(f"SKIP: {reason}")
    sys.exit(SKIP)


def run(*cmd, check=True):
    return subprocess.run(cmd, check=check, capture_output=True, text=True)


class Host:
    """A network namespace held by a sleeping process; commands enter it with nsenter."""

    def __init__(self, index):
        self.index = index
        self.address = f"{SUBNET}.{index}"
        self.holder = subprocess.Popen(["unshare", "-n", "sleep", "600"])
        own = os.readlink("/proc/self/ns/net")
        for _ in range(100):
            try:
                if os.readlink(f"/proc/{self.holder.pid}/ns/net") != own:
                    break
            except FileNotFoundError:
                pass
            time.sleep(0.01)
        else:
            raise RuntimeError(f"host {index}: its namespace did not appear")
        self.port = f"vgp{index}"  # the bridge's end of the link
        run("ip", "link", "add", self.port, "type", "veth", "peer", "name", f"vgh{index}")
        run("ip", "link", "set", f"vgh{index}", "netns", str(self.holder.pid))
        run("ip", "link", "set", self.port, "master", "vgbr", "up")
        self.sh("ip", "link", "set", "lo", "up")
        self.sh("sysctl", "-q", "-w",
                f"net.ipv4.neigh.vgh{index}.unres_qlen_bytes={UNRES_QLEN_BYTES}")
        self.sh("ip", "addr", "add", f"{self.address}/24", "dev", f"vgh{index}")
        self.sh("ip", "link", "set", f"vgh{index}", "up")

    def command(self, *cmd):
        return ["nsenter", "-t", str(self.holder.pid), "-n", "--", *cmd]

    def sh(self, *cmd):
        return run(*self.command(*cmd))

    def spawn(self, cmd, env, stdout, stderr):
        return subprocess.Popen(self.command(*cmd), env=env, stdout=stdout, stderr=stderr)

    def link(self, up):
        run("ip", "link", "set", self.port, "up" if up else "down")

    def close(self):
        self.holder.kill()
        self.holder.wait()


def check_machine():
    if os.geteuid() != 0:
        skip("network namespaces need root (CAP_SYS_ADMIN, CAP_NET_ADMIN)")
    for tool in ("unshare", "nsenter", "ip"):
        if shutil.which(tool) is None:
            skip(f"'{tool}' not found (util-linux, iproute2)")
    probe = subprocess.run(["unshare", "-n", "sh", "-c",
                            "ip link add vgprobe0 type veth peer name vgprobe1 && "
                            "ip link add vgprobebr type bridge"],
                           capture_output=True, text=True)
    if probe.returncode != 0:
        skip("cannot make a network namespace with veth and bridge here: "
             + (probe.stderr.strip() or f"exit {probe.returncode}"))


def room_config(script, host, peers, directory, security=None, identity=None):
    args = [script, "--address", host.address]
    for p in peers:
        args += ["--peer", p.address]
    name = f"host{host.index}"
    if security:
        args += ["--security", security, "--identity", identity]
        name += "-" + identity
    path = os.path.join(directory, name + ".xml")
    with open(path, "w") as f:
        subprocess.run(args, check=True, stdout=f)
    return path


def dds_env(config):
    env = dict(os.environ)
    env["CYCLONEDDS_URI"] = "file://" + config
    env.pop("VG_DOMAIN", None)
    return env


def poses_of(lines, device):
    return [s["received_ns"] for s in lines if s.get("device") == device
            and s.get("topic") in ("pose6", "pose4") and s.get("state") == "tracking"]


def presence_events(stderr, device, topic):
    """(kind, ns) from vg-echo's 'vg/pose6 'hand-a': gone at N ns' and 'back at N ns' lines."""
    out = []
    prefix = f"vg-echo: {topic} '{device}': "
    for line in stderr.splitlines():
        if line.startswith(prefix):
            words = line[len(prefix):].split()
            out.append((words[0], int(words[2])))
    return out


class Failures:
    def __init__(self):
        self.messages = []

    def check(self, ok, message):
        print(("ok   " if ok else "FAIL ") + message)
        if not ok:
            self.messages.append(message)


def make_room(args, work):
    """The room's security files: two trackers, a viewer, an intruder with a viewer's rights,
    and a stranger from another room. Returns (room dir, stranger's room dir)."""
    room, other = os.path.join(work, "room"), os.path.join(work, "other-room")
    run(args.room_security, "--out", room, "--tracker", "tracker-a", "--tracker", "wand-b",
        "--tracker", "cam0", "--tracker", "cam1", "--fusion", "fuse", "--viewer", "wall",
        "--viewer", "intruder")
    run(args.room_security, "--out", other, "--tracker", "stranger")
    return room, other


def spawn_tracker(host, args, config, work, mode, device, fps=60):
    source = {"mouse6d": f"synthetic:mouse6d-lissajous?fps={fps}&loop=1",
              "mouse4d": f"synthetic:mouse4d-grid?fps={fps}&loop=1"}[mode]
    log = open(os.path.join(work, f"tracker-{device}.log"), "w")
    return host.spawn([args.tracker, "--mode", mode, "--source", source, "--device-id", device,
                       "--domain", "7", "--duration", MAX_RUN_S], dds_env(config), log,
                      subprocess.STDOUT)


def make_rig(args, work):
    """The rig's files (rig.yaml, camK/camera.yaml) without rendering: the rig cameras render
    live in the trackers."""
    rig = os.path.join(work, "rig")
    run(args.synth, "--scene", "mouse6d-lissajous", "--rig", "2", "--rig-spread", "60",
        "--truth-only", "--frames", "1", "-q", "--out", rig)
    return rig


def spawn_rig_tracker(host, args, config, work, rig, camera):
    source = (f"synthetic:mouse6d-lissajous?rig={rig}/rig.yaml&camera={camera}"
              f"&fps={RIG_FPS[camera]}")
    log = open(os.path.join(work, f"tracker-{camera}.log"), "w")
    return host.spawn([args.tracker, "--mode", "mouse6d", "--source", source, "--camera",
                       os.path.join(rig, camera, "camera.yaml"), "--device-id", "hand",
                       "--publish-observations", "--camera-id", camera, "--filter", "none",
                       "--domain", "7", "--duration", MAX_RUN_S, "--record",
                       os.path.join(work, f"{camera}.jsonl")], dds_env(config), log,
                      subprocess.STDOUT)


def spawn_fuse(host, args, config, work, rig):
    log = open(os.path.join(work, "fuse.log"), "w")
    return host.spawn([args.fuse, "--rig", os.path.join(rig, "rig.yaml"), "--device", "hand",
                       "--domain", "7", "--duration", MAX_RUN_S, "--record",
                       os.path.join(work, "fused.jsonl")], dds_env(config), log, log)


def spawn_viewer(host, args, env, work):
    """vg-viewer on host 3 for 12 s: it ends while both trackers still run."""
    interaction = os.path.join(work, "interaction.json")
    with open(interaction, "w") as f:
        json.dump({"roles": {"manipulate": "hand-fused", "navigate": "wand-b", "laser": ""}}, f)
    log = open(os.path.join(work, "viewer.log"), "w")
    return host.spawn(["xvfb-run", "-a", "-s", "-screen 0 800x600x24", args.viewer, args.scene,
                       "--offscreen", "--size", "640x480", "--domain", "7", "--duration", "12",
                       "--interaction", interaction], env, log, subprocess.STDOUT)


def verify_viewer(f, codes, work):
    log = open(os.path.join(work, "viewer.log")).read()
    samples = [int(l.split()[1].rstrip(",")) for l in log.splitlines() if l.startswith("samples ")]
    # Each role's line names the device and ends with its tracker's (or vg-fuse's) last status,
    # so the samples of vg-fuse on host 5 and of host 2 reached the viewer (its state may be
    # "lost" at the end: a frame of the path).
    roles = [l for l in log.splitlines() if "(hand-fused)" in l or "(wand-b)" in l]
    f.check(codes["viewer"] == 0 and samples and samples[-1] > 300 and len(roles) == 2
            and all("[tracker: " in l for l in roles),
            f"vg-viewer on host 3 ran on hand-fused and wand-b (exit {codes['viewer']}, samples "
            f"{samples[-1] if samples else 'none'}, final state: "
            + "; ".join(roles) + ")")


def stop(procs):
    """SIGINT to the trackers, then (their last samples delivered) to vg-fuse and vg-echo; the
    viewer ends by its --duration. Returns every exit status."""
    last = ("fuse", "echo", "viewer")
    for name, p in procs.items():
        if name not in last and p.poll() is None:
            p.send_signal(signal.SIGINT)
    time.sleep(0.5)
    for name in ("fuse", "echo"):
        if name in procs and procs[name].poll() is None:
            procs[name].send_signal(signal.SIGINT)
    return {name: p.wait(timeout=30) for name, p in procs.items()}


def scenario(args, work):
    run("ip", "link", "add", "vgbr", "type", "bridge")
    run("ip", "link", "set", "vgbr", "up")
    hosts = [Host(i) for i in (1, 2, 3, 4, 5)]
    procs = {}
    try:
        room = make_room(args, work) if args.secure else (None, None)

        written = {}

        def config(host, identity=None, security=room[0]):
            # Each file once: a process may still be reading it when another one starts.
            key = (host.index, identity if args.secure else None, security)
            if key not in written:
                peers = [p for p in hosts if p is not host]
                written[key] = (room_config(args.room_config, host, peers, work, security,
                                            identity) if args.secure else
                                room_config(args.room_config, host, peers, work))
            return written[key]

        echo_out = open(os.path.join(work, "echo.jsonl"), "w")
        echo_err = open(os.path.join(work, "echo.log"), "w")
        procs["echo"] = hosts[2].spawn(
            [args.echo, "--domain", "7", "--duration", MAX_RUN_S, "--no-status"],
            dds_env(config(hosts[2], "wall")), echo_out, echo_err)
        if args.viewer:
            procs["viewer"] = spawn_viewer(hosts[2], args, dds_env(config(hosts[2], "wall")),
                                           work)
        rig = make_rig(args, work)
        procs["fuse"] = spawn_fuse(hosts[4], args, config(hosts[4], "fuse"), work, rig)
        time.sleep(1.0)
        procs[CUT] = spawn_rig_tracker(hosts[0], args, config(hosts[0], CUT), work, rig, CUT)
        procs[KEPT] = spawn_rig_tracker(hosts[3], args, config(hosts[3], KEPT), work, rig, KEPT)
        procs["hand-a"] = spawn_tracker(hosts[0], args, config(hosts[0], "tracker-a"), work,
                                        "mouse6d", "hand-a")
        procs["wand-b"] = spawn_tracker(hosts[1], args, config(hosts[1], "wand-b"), work,
                                        "mouse4d", "wand-b")
        if args.secure and not args.latency:
            plain = room_config(args.room_config, hosts[0], hosts[1:], work)
            # At 15 Hz: they only have to try, and the machine has two cores.
            procs["anon"] = spawn_tracker(hosts[0], args, plain, work, "mouse6d", "anon", 15)
            procs["stranger"] = spawn_tracker(hosts[0], args, config(hosts[0], "stranger", room[1]),
                                              work, "mouse6d", "stranger", 15)
            procs["intruder"] = spawn_tracker(hosts[1], args, config(hosts[1], "intruder"), work,
                                              "mouse6d", "intruder", 15)
        if args.latency:  # no cut: 13 s of both trackers
            time.sleep(13.0)
            return 0, 0, stop(procs)
        time.sleep(5.0)
        cut_ns = time.monotonic_ns()
        hosts[0].link(False)
        print(f"host 1's link cut at {cut_ns} ns (monotonic)")
        time.sleep(4.0)
        restore_ns = time.monotonic_ns()
        hosts[0].link(True)
        print(f"host 1's link restored at {restore_ns} ns")
        time.sleep(5.0)
        return cut_ns, restore_ns, stop(procs)
    finally:
        for p in procs.values():
            if p.poll() is None:
                p.kill()
        for h in hosts:
            h.close()  # their veth pairs go with their namespaces
        run("ip", "link", "del", "vgbr", check=False)


def latency_line(lines, device):
    ms = sorted((s["received_ns"] - s["stamp_ns"]) / 1e6 for s in lines
                if s.get("device") == device and s.get("topic") in ("pose6", "pose4"))
    if not ms:
        return "no samples"
    return (f"capture -> received on host 3: median {ms[len(ms) // 2]:.3f} ms, "
            f"p90 {ms[int(len(ms) * 0.9)]:.3f} ms ({len(ms)} samples)")


def verify_secure(f, lines, stderr, codes, work):
    for device in ("anon", "stranger", "intruder"):
        got = [s for s in lines if s.get("device") == device]
        f.check(not got, f"nothing of '{device}' reached host 3: {len(got)} samples")
    f.check(codes["anon"] == 0 and codes["stranger"] == 0,
            f"'anon' and 'stranger' ran (exit {codes['anon']}, {codes['stranger']}): refused by "
            "the room, not by themselves")
    refusals = [l for l in stderr.splitlines() if "handshake" in l and "CN=stranger" in l]
    f.check(bool(refusals), "host 3 reported the stranger's failed handshake: "
            + (refusals[0].split("fsm: ")[-1] if refusals else "nothing"))
    intruder_log = open(os.path.join(work, "tracker-intruder.log")).read()
    f.check(codes["intruder"] != 0 and "Not Allowed By Security" in intruder_log,
            f"'intruder' (a viewer's identity) refused to publish: exit {codes['intruder']}, "
            + (intruder_log.strip().splitlines() or ["(no output)"])[-1])


def fuse_events(log, camera):
    """(kind, stamp ns, rest) from vg-fuse's 'camera 'cam0' out at stamp N ns (why); fusing ...'
    and '... in at stamp N ns; fusing ...' lines."""
    out = []
    prefix = f"vg-fuse: camera '{camera}' "
    for line in log.splitlines():
        if line.startswith(prefix) and " at stamp " in line:
            words = line[len(prefix):].split()
            out.append((words[0], int(words[3]), " ".join(words[5:])))
    return out


def verify_fusion(f, lines, work, cut_ns, restore_ns, codes):
    """vg-fuse on host 5 fusing CUT (host 1, cut) and KEPT (host 4) for host 3."""
    log = open(os.path.join(work, "fuse.log")).read()
    f.check(codes["fuse"] == 0 and codes["cam0"] == 0 and codes["cam1"] == 0,
            f"vg-fuse and the rig's trackers exited 0: fuse {codes['fuse']}, cam0 "
            f"{codes['cam0']}, cam1 {codes['cam1']}")
    fused = poses_of(lines, "hand-fused")
    before = [t for t in fused if t < cut_ns]
    f.check(len(before) > 100, f"host 3 received hand-fused from host 5 before the cut: "
                               f"{len(before)} poses")
    cut = [t for t in fused if cut_ns <= t <= restore_ns]
    gaps = [(y - x) / 1e6 for x, y in zip(cut, cut[1:])]
    f.check(len(cut) > 100 and max(gaps, default=1e9) < 250,
            f"hand-fused kept arriving during the cut: {len(cut)} poses, longest gap "
            f"{max(gaps, default=0):.0f} ms")
    records = (json.loads(l) for l in open(os.path.join(work, CUT + ".jsonl")))
    stamps = [j["stamp_ns"] for j in records if j.get("topic") == "observation6"]
    last = max((t for t in stamps if t < cut_ns), default=None)
    events = fuse_events(log, CUT)
    # Out of the fusion no later than the lease after its last observation before the cut (or
    # already out, not seeing the device), and not in again until the restore.
    outs = [e for e in events if e[0] == "out" and e[1] < restore_ns]
    if outs and last is not None:
        noticed = (outs[-1][1] - last) / 1e6
        again = [e for e in events if e[0] == "in" and outs[-1][1] < e[1] < restore_ns]
        f.check(noticed <= LEASE_S * 1e3 and not again,
                f"vg-fuse: {CUT} out {noticed:.0f} ms after its last observation before the cut "
                f"(lease 500 ms), until the restore: '{outs[-1][2]}'")
    else:
        f.check(False, f"vg-fuse reported {CUT} out during the cut (last {CUT} stamp {last}, "
                       f"events {events})")
    back = [e for e in events if e[0] == "in" and e[1] > restore_ns]
    # Within the 3 s discovery allows for hand-a, plus the 1.2 s in which cam1's tracker may not
    # see the device (its span of the script's period, where it cannot join).
    f.check(bool(back) and (back[0][1] - restore_ns) / 1e9 <= 4.2,
            f"vg-fuse: {CUT} back in "
            + (f"{(back[0][1] - restore_ns) / 1e6:.0f} ms after the restore: '{back[0][2]}'"
               if back else f"never (events {events})"))
    status = [json.loads(l) for l in open(os.path.join(work, "fused.jsonl"))]
    status = [(j["publish_ns"], j["message"]) for j in status if j.get("topic") == "status"]
    during = [m for t, m in status if cut_ns + LEASE_S * 1e9 < t < restore_ns]
    after = [m for t, m in status if t > restore_ns]
    f.check(f"cameras {KEPT}" in during and all(m in (f"cameras {KEPT}", "cameras none")
                                                for m in during),
            f"vg-fuse's status during the cut: {sorted(set(during))} ({len(during)} samples)")
    both_before = [m for t, m in status if t < cut_ns and m == "cameras cam0+cam1"]
    f.check(bool(both_before) and "cameras cam0+cam1" in after,
            f"vg-fuse's status 'cameras cam0+cam1' before the cut ({len(both_before)}) and after "
            f"the restore ({after.count('cameras cam0+cam1')} of {len(after)})")
    closing = [l for l in log.splitlines() if " observations, " in l]
    print("vg-fuse: " + (closing[-1].split("vg-fuse: ")[-1] if closing else "no closing line"))


def verify_cut_host(f, work, cut_ns, restore_ns):
    """Host 1's trackers go on while their link is down: cam1's record has a pose of every
    frame, and neither reports a frame's processing held up (their status lines' 'max')."""
    stamps = sorted(s["stamp_ns"] for s in map(json.loads, open(os.path.join(work, f"{CUT}.jsonl")))
                    if s.get("topic") == "pose6" and cut_ns <= s["stamp_ns"] <= restore_ns)
    gaps = [(y - x) / 1e6 for x, y in zip(stamps, stamps[1:])]
    f.check(len(stamps) > 100 and max(gaps, default=1e9) < 250,
            f"{CUT}'s tracker on host 1 recorded during the cut: {len(stamps)} poses, longest "
            f"gap {max(gaps, default=0):.0f} ms")
    for log in ("tracker-hand-a.log", f"tracker-{CUT}.log"):
        text = open(os.path.join(work, log)).read()
        worst = max((float(m) for m in re.findall(r"latency [0-9.]+ ms \(max ([0-9.]+)\)", text)),
                    default=None)
        f.check(worst is not None and worst < 250,
                f"{log}: processing latency at most {worst} ms (a DDS write blocked by the "
                "cut link would hold a frame for seconds)")


def verify(args, work, cut_ns, restore_ns, codes):
    lines = [json.loads(l) for l in open(os.path.join(work, "echo.jsonl"))]
    stderr = open(os.path.join(work, "echo.log")).read()
    f = Failures()
    f.check(codes["hand-a"] == 0 and codes["wand-b"] == 0 and codes["echo"] == 0,
            f"trackers and vg-echo exited 0: {codes}")
    a, b = poses_of(lines, "hand-a"), poses_of(lines, "wand-b")
    f.check(len(a) > 100 and len(b) > 100,
            f"host 3 received tracked poses of both other hosts: hand-a {len(a)}, wand-b {len(b)}")
    before = [t for t in a if t < cut_ns]
    during = [t for t in a if cut_ns + LEASE_S * 1e9 < t < restore_ns]
    after = [t for t in a if t > restore_ns]
    f.check(len(before) > 50, f"hand-a before the cut: {len(before)} poses")
    f.check(not during, f"no hand-a pose while its link was down: {len(during)}")
    events = presence_events(stderr, "hand-a", "vg/pose6")
    gone = [ns for kind, ns in events if kind == "gone" and cut_ns < ns < restore_ns]
    back = [ns for kind, ns in events if kind == "back" and ns > restore_ns]
    if before and gone:
        noticed = (gone[0] - before[-1]) / 1e6
        # The lease, then Cyclone's lease check and vg-echo's 100 ms poll, which a busy 2-core
        # machine (the secured room's handshakes included) can delay by a few hundred ms.
        f.check(noticed <= LEASE_S * 1e3 + 500,
                f"hand-a reported gone {noticed:.0f} ms after its last pose (lease 500 ms)")
    else:
        f.check(False, f"hand-a reported gone during the cut (events {events})")
    if after and back:
        f.check((after[0] - restore_ns) / 1e9 <= 3.0,
                f"hand-a back {(after[0] - restore_ns) / 1e6:.0f} ms after the link was "
                f"restored, {len(after)} poses after it, 'back' reported")
    else:
        f.check(False, f"hand-a back after the link was restored ({len(after)} poses, "
                       f"events {events})")
    b_cut = [t for t in b if cut_ns <= t <= restore_ns]
    gaps = [(y - x) / 1e6 for x, y in zip(b_cut, b_cut[1:])]
    f.check(len(b_cut) > 150 and max(gaps, default=1e9) < 250,
            f"wand-b kept arriving during the cut: {len(b_cut)} poses, longest gap "
            f"{max(gaps, default=0):.0f} ms")
    b_events = presence_events(stderr, "wand-b", "vg/pose4")
    f.check(not [e for e in b_events if e[1] < restore_ns + 2e9],
            f"wand-b never reported gone during the run: {b_events}")
    verify_cut_host(f, work, cut_ns, restore_ns)
    verify_fusion(f, lines, work, cut_ns, restore_ns, codes)
    if args.viewer:
        verify_viewer(f, codes, work)
    if args.secure:
        verify_secure(f, lines, stderr, codes, work)
    for device in ("hand-a", "hand-fused"):
        print(("secured room, " if args.secure else "plain room, ") + f"{device} "
              + latency_line(lines, device))
    return f.messages


def measure_latency(args, work):
    """Both rooms one after the other in this run, the same two trackers and subscriber."""
    figures = []
    for secure in (False, True):
        args.secure = secure
        run_dir = os.path.join(work, "secured" if secure else "plain")
        os.makedirs(run_dir)
        scenario(args, run_dir)
        lines = [json.loads(l) for l in open(os.path.join(run_dir, "echo.jsonl"))]
        for device in ("hand-a", "wand-b", "hand-fused"):
            figures.append(f"{'secured' if secure else 'plain'} room, {device} "
                           + latency_line(lines, device))
    print("\n".join(figures))
    if not args.keep:
        shutil.rmtree(work)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tracker", required=True)
    parser.add_argument("--echo", required=True)
    parser.add_argument("--fuse", required=True, help="vg-fuse")
    parser.add_argument("--synth", required=True, help="vg-synth (the rig's files)")
    parser.add_argument("--room-config", required=True, help="scripts/dds-room-config.sh")
    parser.add_argument("--room-security", help="scripts/dds-room-security.sh (with --secure)")
    parser.add_argument("--secure", action="store_true", help="DDS Security on every machine")
    parser.add_argument("--viewer", help="vg-viewer, run on host 3 (needs xvfb-run)")
    parser.add_argument("--scene", help="the viewer's scene (with --viewer)")
    parser.add_argument("--keep", help="keep the outputs in this directory")
    parser.add_argument("--latency", action="store_true",
                        help="benchmark: no cut, no intruders; the plain room, then the secured "
                             "one, capture -> received of both")
    args = parser.parse_args()
    if bool(args.viewer) != bool(args.scene):
        parser.error("--viewer and --scene go together")
    if args.viewer and shutil.which("xvfb-run") is None:
        parser.error("--viewer needs xvfb-run")
    if (args.secure or args.latency) and not args.room_security:
        parser.error("--secure and --latency need --room-security")
    if os.environ.get("VG_MULTIHOST_INSIDE") != "1":
        check_machine()
        env = dict(os.environ, VG_MULTIHOST_INSIDE="1")
        sys.exit(subprocess.run(["unshare", "-n", sys.executable, *sys.argv], env=env).returncode)
    work = args.keep or tempfile.mkdtemp(prefix="vg-multihost-")
    if args.keep:
        shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work, exist_ok=True)
    if args.latency:
        measure_latency(args, work)
        return
    cut_ns, restore_ns, codes = scenario(args, work)
    failures = verify(args, work, cut_ns, restore_ns, codes)
    if failures:
        print(f"{len(failures)} check(s) failed; outputs in {work}")
        print(open(os.path.join(work, "echo.log")).read())
        sys.exit(1)
    if not args.keep:
        shutil.rmtree(work)
    print("multihost: all checks passed")


if __name__ == "__main__":
    main()
