#!/usr/bin/env python3
"""Checks idl/ros2/ against ROS 2's message definitions.

Each IDL file must hold exactly the DDS type ROS 2's middleware puts on the wire for the
message: module <pkg>::msg::dds_, struct <Type>_, @final, the members of the .msg file in
order with their types. The .msg files come from Debian (ros-geometry-msgs, ros-std-msgs),
read with ROS 2's own parser (python3-rosidl: rosidl_adapter); our IDL is read with ROS 2's IDL
parser (rosidl_parser). Debian's std_msgs are ROS 1's: Header has a seq and a `time` there, so
ROS 2's Header and builtin_interfaces/Time are given below, and Debian's ROS 1 Header is
checked to differ from ROS 2's in exactly those two points.

Usage: check_ros2_idl.py IDL_ROS2_DIR [MSG_SHARE_DIR (default /usr/share)]
Exit 0 all equal, 1 a difference (printed), 77 the definitions or parsers are not installed.
"""
import pathlib
import sys

try:
    from rosidl_adapter.parser import parse_message_string
    from rosidl_parser.definition import BasicType, Message, NamespacedType, UnboundedString
    from rosidl_parser.parser import parse_idl_string
except ImportError as e:
    print(f'SKIPPED: ROS 2 parsers not importable ({e}); apt-get install python3-rosidl')
    sys.exit(77)

# ROS 2's own definitions of the two types Debian has only in their ROS 1 form.
ROS2_DEFINITIONS = {
    ('builtin_interfaces', 'Time'): 'int32 sec\nuint32 nanosec\n',
    ('std_msgs', 'Header'): 'builtin_interfaces/Time stamp\nstring frame_id\n',
}
# The .msg primitive types used here as ROS 2 types them in IDL (ROS 2 design, "Interface
# definition": rosidl_adapter's MSG_TYPE_TO_IDL, which needs empy to import).
MSG_TYPE_TO_IDL = {'bool': 'boolean', 'int32': 'int32', 'uint32': 'uint32', 'float64': 'double',
                   'string': 'string', 'time': 'time'}  # time: ROS 1 only
FROM_DEBIAN = [('geometry_msgs', 'Point'), ('geometry_msgs', 'Quaternion'),
               ('geometry_msgs', 'Pose'), ('geometry_msgs', 'PoseStamped'),
               ('geometry_msgs', 'PointStamped'), ('std_msgs', 'Bool')]


def dds_name(pkg, name):
    return f'{pkg}::msg::dds_::{name}_'


def expected_members(pkg, name, text):
    """(member, IDL type) of a .msg as ROS 2's middleware types it."""
    out = []
    for f in parse_message_string(pkg, name, text).fields:
        t = f.type
        if t.is_array:
            raise SystemExit(f'{pkg}/{name}.{f.name}: arrays are not expected here')
        if t.pkg_name is None:
            out.append((f.name, MSG_TYPE_TO_IDL[t.type]))
        else:
            # A bare "Header" is std_msgs/Header in ROS 1 and ROS 2 alike.
            type_pkg = 'std_msgs' if t.type == 'Header' else t.pkg_name
            out.append((f.name, dds_name(type_pkg, t.type)))
    return out


def idl_members(path):
    """(namespaces, struct name, annotations, [(member, type)]) of our IDL file."""
    messages = parse_idl_string(path.read_text(encoding='utf-8')).get_elements_of_type(Message)
    if len(messages) != 1:
        raise SystemExit(f'{path}: {len(messages)} structs, expected 1')
    s = messages[0].structure
    members = []
    for m in s.members:
        if isinstance(m.type, BasicType):
            members.append((m.name, m.type.typename))
        elif isinstance(m.type, UnboundedString):
            members.append((m.name, 'string'))
        elif isinstance(m.type, NamespacedType):
            members.append((m.name, '::'.join(list(m.type.namespaces) + [m.type.name])))
        else:
            members.append((m.name, type(m.type).__name__))
    return (list(s.namespaced_type.namespaces), s.namespaced_type.name,
            [a.name for a in s.annotations], members)


def check_ros1_header(share):
    """Debian's ROS 1 Header = ROS 2's Header plus seq, with `time` for builtin_interfaces/Time."""
    ros1 = expected_members('std_msgs', 'Header',
                            (share / 'std_msgs/msg/Header.msg').read_text(encoding='utf-8'))
    ros2 = expected_members('std_msgs', 'Header', ROS2_DEFINITIONS[('std_msgs', 'Header')])
    mapped = [(n, dds_name('builtin_interfaces', 'Time') if t == 'time' else t)
              for n, t in ros1 if n != 'seq']
    if mapped != ros2 or [n for n, _ in ros1][0] != 'seq':
        return [f'Debian std_msgs/Header {ros1} is not ROS 2 Header {ros2} plus seq']
    return []


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    idl_dir = pathlib.Path(sys.argv[1])
    share = pathlib.Path(sys.argv[2] if len(sys.argv) > 2 else '/usr/share')
    missing = [f'{share}/{p}/msg/{n}.msg' for p, n in FROM_DEBIAN
               if not (share / p / 'msg' / f'{n}.msg').exists()]
    if missing:
        print(f'SKIPPED: not installed: {", ".join(missing)} '
              '(apt-get install ros-geometry-msgs ros-std-msgs)')
        return 77
    definitions = dict(ROS2_DEFINITIONS)
    for pkg, name in FROM_DEBIAN:
        definitions[(pkg, name)] = (share / pkg / 'msg' / f'{name}.msg').read_text(encoding='utf-8')
    errors = check_ros1_header(share)
    members = 0
    for (pkg, name), text in sorted(definitions.items()):
        path = idl_dir / pkg / 'msg' / f'{name}.idl'
        if not path.exists():
            errors.append(f'{path}: missing')
            continue
        namespaces, struct, annotations, got = idl_members(path)
        want = expected_members(pkg, name, text)
        if namespaces != [pkg, 'msg', 'dds_'] or struct != f'{name}_':
            errors.append(f'{path}: type {"::".join(namespaces + [struct])}, '
                          f'ROS 2 names it {dds_name(pkg, name)}')
        if 'final' not in annotations:
            errors.append(f'{path}: not @final (ROS 2 sends plain CDR, XCDR1)')
        if got != want:
            errors.append(f'{path}: members {got}, ROS 2 defines {want}')
        members += len(want)
        print(f'{dds_name(pkg, name)}: {", ".join(f"{t} {n}" for n, t in want)}')
    for e in errors:
        print('DIFFERENCE: ' + e)
    print(f'idl/ros2: {len(definitions)} types, {members} members checked against ROS 2 '
          f'definitions ({len(FROM_DEBIAN)} from Debian .msg files, Time and Header from ROS 2; '
          f'Debian\'s ROS 1 Header checked to be ROS 2\'s plus seq): {len(errors)} differences')
    return 1 if errors else 0


if __name__ == '__main__':
    sys.exit(main())
