#!/usr/bin/env python3
"""Writes rm501_frh4.urdf: the 6-DoF arm after the Mitsubishi RM-501 (plus a
sixth axis before the TCP, as in Bierbaum et al. 2009, Sec. III) carrying a
9-DoF five-finger hand after the FRH-4 (Fig. 1). Dimensions, limits and masses
are explained in docs/robot.md; the numbers live here once, so that the URDF
stays consistent. Run: python3 make_rm501_frh4.py > rm501_frh4.urdf
"""
import math

PI = math.pi
out = []


def v(x):
    return " ".join(f"{c:.10g}" for c in x)


def inertial_cylinder(mass, radius, length, com, along):
    """Solid cylinder inertia about its centre, axis along 'x', 'y' or 'z' of the link."""
    axial = mass * radius * radius / 2
    perp = mass * (3 * radius * radius + length * length) / 12
    ixx, iyy, izz = (axial, perp, perp) if along == "x" else (perp, axial, perp) if along == "y" else (perp, perp, axial)
    return (f'    <inertial>\n      <origin xyz="{v(com)}" rpy="0 0 0"/>\n      <mass value="{mass:.6g}"/>\n'
            f'      <inertia ixx="{ixx:.6g}" ixy="0" ixz="0" iyy="{iyy:.6g}" iyz="0" izz="{izz:.6g}"/>\n    </inertial>\n')


def inertial_box(mass, size, com):
    a, b, c = size
    return (f'    <inertial>\n      <origin xyz="{v(com)}" rpy="0 0 0"/>\n      <mass value="{mass:.6g}"/>\n'
            f'      <inertia ixx="{mass * (b * b + c * c) / 12:.6g}" ixy="0" ixz="0" iyy="{mass * (a * a + c * c) / 12:.6g}" iyz="0" izz="{mass * (a * a + b * b) / 12:.6g}"/>\n    </inertial>\n')


AXIS_RPY = {"x": (0, PI / 2, 0), "y": (PI / 2, 0, 0), "z": (0, 0, 0)}


def capsule(name, radius, start, end, along):
    """A collision cylinder whose inscribed capsule (what the simulation uses) covers
    the segment [start, end] along the link axis 'along' (negative values allowed)."""
    centre = [0.0, 0.0, 0.0]
    index = "xyz".index(along)
    centre[index] = (start + end) / 2
    length = abs(end - start) + 2 * radius
    return (f'    <collision name="{name}">\n      <origin xyz="{v(centre)}" rpy="{v(AXIS_RPY[along])}"/>\n'
            f'      <geometry><cylinder radius="{radius:.6g}" length="{length:.6g}"/></geometry>\n    </collision>\n')


def box(name, size, centre):
    return (f'    <collision name="{name}">\n      <origin xyz="{v(centre)}" rpy="0 0 0"/>\n'
            f'      <geometry><box size="{v(size)}"/></geometry>\n    </collision>\n')


def visual_of(collision_text):
    return collision_text.replace("<collision", "<visual").replace("</collision>", "</visual>")


def link(name, inertial, collisions):
    body = "".join(visual_of(c) for c in collisions) + "".join(collisions)
    out.append(f'  <link name="{name}">\n{inertial}{body}  </link>\n')


def joint(name, parent, child, xyz, axis, lower, upper, effort, velocity, friction, damping, rpy=(0, 0, 0)):
    out.append(f'  <joint name="{name}" type="revolute">\n    <parent link="{parent}"/>\n    <child link="{child}"/>\n'
               f'    <origin xyz="{v(xyz)}" rpy="{v(rpy)}"/>\n    <axis xyz="{v(axis)}"/>\n'
               f'    <limit lower="{lower:.6g}" upper="{upper:.6g}" effort="{effort:.6g}" velocity="{velocity:.6g}"/>\n'
               f'    <dynamics damping="{damping:.6g}" friction="{friction:.6g}"/>\n  </joint>\n')


def segment(name, mass, radius, length, along, sign=1):
    """A straight link: a capsule from the joint to `length` along the link axis
    'along' (sign -1: the negative direction), its centre of mass halfway."""
    com = [0.0, 0.0, 0.0]
    com["xyz".index(along)] = sign * length / 2
    link(name, inertial_cylinder(mass, radius, length, com, along), [capsule(name, radius, 0.0, sign * length, along)])


def fixed(name, parent, child, xyz, rpy=(0, 0, 0)):
    out.append(f'  <joint name="{name}" type="fixed">\n    <parent link="{parent}"/>\n    <child link="{child}"/>\n'
               f'    <origin xyz="{v(xyz)}" rpy="{v(rpy)}"/>\n  </joint>\n')


# ---- arm (RM-501 "Movemaster" kinematics, scaled up about 1.7x) ----
SHOULDER_HEIGHT = 0.30   # above the ground
BASE_HEIGHT = 0.10
UPPER_ARM = 0.35
FOREARM = 0.30
WRIST_PITCH_LINK = 0.04
WRIST_ROLL_LINK = 0.05
HAND_MOUNT = 0.03

link("base", inertial_box(8.0, (0.2, 0.2, BASE_HEIGHT), (0, 0, BASE_HEIGHT / 2)),
     [box("base", (0.2, 0.2, BASE_HEIGHT), (0, 0, BASE_HEIGHT / 2))])
joint("waist", "base", "waist_link", (0, 0, BASE_HEIGHT), (0, 0, 1), -2.6, 2.6, 60, 1.5, 2.0, 0.5)
link("waist_link", inertial_cylinder(3.0, 0.06, SHOULDER_HEIGHT - BASE_HEIGHT, (0, 0, 0.1), "z"),
     [capsule("waist_link", 0.06, 0.06, SHOULDER_HEIGHT - BASE_HEIGHT, "z")])
joint("shoulder", "waist_link", "upper_arm", (0, 0, SHOULDER_HEIGHT - BASE_HEIGHT), (0, 1, 0), -0.9, 1.9, 60, 1.5, 2.0, 0.5)
segment("upper_arm", 1.2, 0.04, UPPER_ARM, "z")
joint("elbow", "upper_arm", "forearm", (0, 0, UPPER_ARM), (0, 1, 0), -0.2, 2.6, 40, 1.5, 1.5, 0.4)
segment("forearm", 0.8, 0.035, FOREARM, "z")
joint("wrist_pitch", "forearm", "wrist_pitch_link", (0, 0, FOREARM), (0, 1, 0), -2.0, 2.0, 15, 2.0, 0.5, 0.1)
segment("wrist_pitch_link", 0.2, 0.035, WRIST_PITCH_LINK, "z")
joint("wrist_roll", "wrist_pitch_link", "wrist_roll_link", (0, 0, WRIST_PITCH_LINK), (0, 0, 1), -3.0, 3.0, 15, 2.0, 0.5, 0.1)
segment("wrist_roll_link", 0.2, 0.03, WRIST_ROLL_LINK, "z")
# The sixth axis (added before the TCP, Sec. III): about the palm normal.
joint("wrist_yaw", "wrist_roll_link", "hand_mount", (0, 0, WRIST_ROLL_LINK), (1, 0, 0), -1.5, 1.5, 15, 2.0, 0.5, 0.1)
# The hand mount is welded to the palm; its mass is counted in the palm's, so
# that the rigid body's centre of mass stays at the TCP (see the palm).
link("hand_mount", "", [capsule("hand_mount", 0.03, 0.0, HAND_MOUNT, "z")])
# Palm frame: x along the fingers, z the palm's outward normal, y toward the
# pinkie (right hand). In the zero configuration the arm points up (+Z) and the
# palm faces +X.
fixed("hand_mount_to_palm", "hand_mount", "palm", (0, 0, HAND_MOUNT), (PI, -PI / 2, 0))

# ---- hand (FRH-4 after Fig. 1, human sized) ----
PALM_LENGTH = 0.10
PALM_WIDTH = 0.085
PALM_THICKNESS = 0.03
# The palm's centre of mass sits at the TCP (on the palmar face), where the
# TCP's linear motor acts.
link("palm", inertial_box(0.45, (PALM_LENGTH, PALM_WIDTH, PALM_THICKNESS), (PALM_LENGTH / 2, 0, PALM_THICKNESS / 2)),
     [box("palm", (PALM_LENGTH, PALM_WIDTH, 0.026), (PALM_LENGTH / 2, 0, -0.002)),
      box("palm_sensor", (0.07, 0.07, 0.004), (PALM_LENGTH / 2, 0, 0.013))])
fixed("palm_to_tcp", "palm", "tcp", (PALM_LENGTH / 2, 0, PALM_THICKNESS / 2))
out.append('  <link name="tcp"/>\n')

FINGER_RADIUS = 0.009
SENSOR_LENGTH = 0.02
FINGER_FRICTION = 0.01
FINGER_DAMPING = 0.001
FINGER_EFFORT = 0.4
FINGER_VELOCITY = 2.0
FLEX = (0, -1, 0)   # flexion turns the finger toward the palm normal (+z)


def finger_joint(name, parent, child, xyz, axis, lower, upper):
    """A joint of the hand: all of them have the same actuator, friction and damping."""
    joint(name, parent, child, xyz, axis, lower, upper, FINGER_EFFORT, FINGER_VELOCITY, FINGER_FRICTION, FINGER_DAMPING)


PAD_TILT = math.radians(30)   # fingertip pad normal: palmar, tilted toward the tip


def pad_centre(length, along, sign, radius=FINGER_RADIUS):
    """Where the tip cap's surface normal equals the pad normal (the RCP)."""
    centre = [0.0, 0.0, 0.0]
    centre["xyz".index(along)] = sign * (length + radius * math.sin(PAD_TILT))
    palmar = 0 if along == "y" else 2   # thumb pads face +x, finger pads +z
    centre[palmar] = radius * math.cos(PAD_TILT)
    return centre


def tip_link(name, sensor, length, mass, along, sign, radius=FINGER_RADIUS):
    """Last link of a finger: a body capsule and the fingertip sensor capsule.
    Its centre of mass sits at the RCP (the pad centre): ODE's linear motor,
    the virtual actuator, acts at the centre of mass."""
    com = pad_centre(length, along, sign, radius)
    link(name, inertial_cylinder(mass, radius, length, com, along),
         [capsule(name, radius, 0.0, sign * (length - SENSOR_LENGTH - 0.004), along),
          capsule(sensor + "_sensor", radius, sign * (length - SENSOR_LENGTH), sign * length, along)])


# Thumb: rotation into opposition (about the palm's long axis), then two flexion joints.
finger_joint("thumb_rotation", "palm", "thumb_base", (0.025, -0.035, 0), (-1, 0, 0), -0.1, 1.75)
segment("thumb_base", 0.03, 0.01, 0.03, "y", -1)
finger_joint("thumb_mcp", "thumb_base", "thumb_proximal", (0, -0.03, 0), (0, 0, 1), -0.2, 1.3)
segment("thumb_proximal", 0.025, 0.0095, 0.04, "y", -1)
finger_joint("thumb_ip", "thumb_proximal", "thumb_distal", (0, -0.04, 0), (0, 0, 1), 0.0, 1.4)
tip_link("thumb_distal", "thumb", 0.035, 0.02, "y", -1)

# Index and middle: two joints each (the distal interphalangeal joint is
# coupled rigidly into the distal link); ring and pinkie: one joint each.
for finger, y, proximal, distal in (("index", -0.033, 0.045, 0.045), ("middle", -0.011, 0.05, 0.05)):
    finger_joint(f"{finger}_mcp", "palm", f"{finger}_proximal", (PALM_LENGTH, y, 0), FLEX, -0.25, 1.6)
    segment(f"{finger}_proximal", 0.03, 0.0095, proximal, "x")
    finger_joint(f"{finger}_pip", f"{finger}_proximal", f"{finger}_distal", (proximal, 0, 0), FLEX, 0.0, 1.75)
    tip_link(f"{finger}_distal", finger, distal, 0.02, "x", 1)
for finger, x, y, length, mass in (("ring", 0.097, 0.011, 0.085, 0.045), ("pinkie", 0.092, 0.033, 0.07, 0.035)):
    finger_joint(f"{finger}_mcp", "palm", f"{finger}_finger", (x, y, 0), FLEX, -0.25, 1.6)
    tip_link(f"{finger}_finger", finger, length, mass, "x", 1)

print('<?xml version="1.0"?>')
print("<!-- Generated by make_rm501_frh4.py; edit that script, not this file. See docs/robot.md. -->")
print('<robot name="rm501_frh4">')
print("".join(out), end="")
print("</robot>")
