"""Nico's body: dimensions, joints with infant-like limits, and the URDF generated from them.

All lengths in m, angles in rad, PyBullet world frame (Z up, Nico faces +X,
its left is +Y). The origin of the base link is the midpoint between the
shoulder joints. Every number's source is in README.md beside this file.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from xml.sax.saxutils import quoteattr

from jattn.config import GazeConfig

# --- Infant anthropometry (Snyder et al. 1977, ages 10-13.5 months; README.md) ---
UPPER_ARM_M = 0.147  # shoulder-elbow length
FOREARM_M = 0.107  # elbow-wrist length
HAND_M = 0.090  # hand length, wrist crease to fingertip
HEAD_RADIUS_M = 0.073  # head circumference 46 cm / 2π
INTERPUPILLARY_M = 0.040
SHOULDER_HALF_WIDTH_M = 0.100  # half the ~20 cm biacromial breadth
NECK_M = 0.020  # shoulder line to the neck joints
HEAD_JOINT_M = 0.040  # neck joints to the head-pitch (atlanto-occipital) joint
EYE_HEIGHT_M = 0.050  # head-pitch joint to the eye centres
EYE_FORWARD_M = 0.075  # head centre to eye centres (eyes sit just proud of the skull)
HEAD_CENTRE_BACK_M = 0.005  # head centre behind the neck axis
TORSO_DEPTH_M, TORSO_WIDTH_M, TORSO_HEIGHT_M = 0.10, 0.18, 0.24
UPPER_ARM_RADIUS_M, FOREARM_RADIUS_M = 0.022, 0.018
# The hand is a closed fist in a coloured mitten: a ball whose centre is the tracked point.
MARKER_FROM_WRIST_M = 0.045  # half the 9 cm hand length

BODY_RGBA = (0.82, 0.82, 0.80, 1.0)  # unsaturated, so colour segmentation never fires on Nico
EYE_RGBA = (0.95, 0.95, 0.95, 1.0)


@dataclass(frozen=True)
class JointSpec:
    """One revolute joint: name, axis in its parent frame at zero, limits (rad)."""

    name: str
    lower_rad: float
    upper_rad: float


def _deg(lo: float, hi: float) -> tuple[float, float]:
    return math.radians(lo), math.radians(hi)


# Head: 7 DOF as on Nico (paper III): neck yaw/pitch/roll, head pitch, common eye pitch,
# separate eye yaws. Positive pitch looks down; positive yaw looks to Nico's left.
HEAD_JOINTS: tuple[JointSpec, ...] = (
    JointSpec("neck_yaw", *_deg(-70, 70)),
    JointSpec("neck_pitch", *_deg(-30, 45)),
    JointSpec("neck_roll", *_deg(-30, 30)),
    JointSpec("head_pitch", *_deg(-20, 30)),
    JointSpec("eye_pitch", *_deg(-30, 30)),
    JointSpec("left_eye_yaw", *_deg(-35, 35)),
    JointSpec("right_eye_yaw", *_deg(-35, 35)),
)

# Arm: 6 DOF, two each at shoulder, elbow and wrist (paper III; docs/design.md §4). At zero the arm
# hangs straight down; flexion raises it forward, abduction raises it sideways.
ARM_JOINTS: tuple[tuple[str, float, float], ...] = (
    ("shoulder_flexion", *_deg(-40, 170)),
    ("shoulder_abduction", *_deg(-45, 150)),  # negative: across the front of the body
    ("humeral_rotation", *_deg(-70, 90)),
    ("elbow_flexion", *_deg(0, 145)),
    ("wrist_flexion", *_deg(-70, 70)),
    ("wrist_deviation", *_deg(-25, 30)),
)
# The two "elbow" joints dropped from the Jacobian when pointing (paper eq. 3), and the two
# shoulder joints that then aim the stretched arm.
ELBOW_JOINTS = (2, 3)
ELBOW_FLEXION = ELBOW_JOINTS[1]  # 0 = straight (its lower limit): where pointing happens
SHOULDER_JOINTS = (0, 1)


@dataclass(frozen=True)
class Gaze:
    """Where Nico's head and eyes are turned: the seven head joints in ``HEAD_JOINTS`` order (deg;
    positive pitch looks down, positive yaw toward Nico's left)."""

    degrees: tuple[float, ...] = (0.0,) * len(HEAD_JOINTS)

    @classmethod
    def of(cls, settings: GazeConfig) -> Gaze:
        """The gaze a config section describes."""
        return cls(tuple(float(getattr(settings, f"{spec.name}_deg")) for spec in HEAD_JOINTS))

    def angle_deg(self, joint: str) -> float:
        return self.degrees[_HEAD_INDEX[joint]]

    def turned(self, **degrees: float) -> Gaze:
        """This gaze with the named joints (``neck_yaw=...``) set to new angles."""
        values = list(self.degrees)
        for joint, value in degrees.items():
            values[_HEAD_INDEX[joint]] = float(value)
        return Gaze(tuple(values))


_HEAD_INDEX = {spec.name: index for index, spec in enumerate(HEAD_JOINTS)}


def arm_joint_names(side: str) -> tuple[str, ...]:
    return tuple(f"{side}_{name}" for name, _, _ in ARM_JOINTS)


def arm_joints(side: str) -> tuple[JointSpec, ...]:
    return tuple(JointSpec(f"{side}_{name}", lo, hi) for name, lo, hi in ARM_JOINTS)


def left_eye_home_world() -> tuple[float, float, float]:
    """Left eye (camera) centre with the head at home: the robot frame's origin, in world."""
    x = -HEAD_CENTRE_BACK_M + EYE_FORWARD_M
    return (x, INTERPUPILLARY_M / 2, NECK_M + HEAD_JOINT_M + EYE_HEIGHT_M)


def urdf_text(marker_radius_m: float = 0.025,
              marker_rgba: dict[str, tuple[float, float, float, float]] | None = None) -> str:
    """Nico's URDF. ``marker_rgba`` maps "left"/"right" to each hand marker's colour."""
    markers = marker_rgba or {"right": (1.0, 1.0, 0.0, 1.0), "left": (0.55, 0.0, 1.0, 1.0)}
    parts = ['<?xml version="1.0"?>', '<robot name="nico">']
    parts += _link("torso", _box(TORSO_DEPTH_M, TORSO_WIDTH_M, TORSO_HEIGHT_M,
                                 (0, 0, -TORSO_HEIGHT_M / 2 + 0.02)), BODY_RGBA)
    parts += _head_chain()
    for side, sign in (("right", -1.0), ("left", 1.0)):
        parts += _arm_chain(side, sign, marker_radius_m, markers[side])
    parts.append("</robot>")
    return "\n".join(parts) + "\n"


def _head_chain() -> list[str]:
    lim = {j.name: j for j in HEAD_JOINTS}
    eye_z = EYE_HEIGHT_M
    chain: list[str] = []
    chain += _link("neck_yaw_link")
    chain += _joint("neck_yaw", "torso", "neck_yaw_link", (0, 0, NECK_M), (0, 0, 1), lim)
    chain += _link("neck_pitch_link")
    chain += _joint("neck_pitch", "neck_yaw_link", "neck_pitch_link", (0, 0, 0), (0, 1, 0), lim)
    chain += _link("neck_link", _cylinder(0.03, HEAD_JOINT_M, (0, 0, HEAD_JOINT_M / 2)), BODY_RGBA)
    chain += _joint("neck_roll", "neck_pitch_link", "neck_link", (0, 0, 0), (1, 0, 0), lim)
    chain += _link("head", _sphere(HEAD_RADIUS_M, (-HEAD_CENTRE_BACK_M, 0, eye_z)), BODY_RGBA)
    chain += _joint("head_pitch", "neck_link", "head", (0, 0, HEAD_JOINT_M), (0, 1, 0), lim)
    chain += _link("eye_bar")
    eye_x = -HEAD_CENTRE_BACK_M + EYE_FORWARD_M
    chain += _joint("eye_pitch", "head", "eye_bar", (eye_x, 0, eye_z), (0, 1, 0), lim)
    for side, sign in (("left", 1.0), ("right", -1.0)):
        chain += _link(f"{side}_eye", _sphere(0.012, (0, 0, 0)), EYE_RGBA, collide=False)
        chain += _joint(f"{side}_eye_yaw", "eye_bar", f"{side}_eye",
                        (0, sign * INTERPUPILLARY_M / 2, 0), (0, 0, 1), lim)
    return chain


def _arm_chain(side: str, sign: float, marker_radius_m: float,
               marker_rgba: tuple[float, float, float, float]) -> list[str]:
    """One arm; ``sign`` is +1 for the left (+Y) side, -1 for the right, mirroring the axes."""
    lim = {j.name: j for j in arm_joints(side)}
    n = f"{side}_"
    chain: list[str] = []
    chain += _link(n + "shoulder_link")
    chain += _joint(n + "shoulder_flexion", "torso", n + "shoulder_link",
                    (0, sign * SHOULDER_HALF_WIDTH_M, 0), (0, -1, 0), lim)
    chain += _link(n + "abduction_link")
    chain += _joint(n + "shoulder_abduction", n + "shoulder_link", n + "abduction_link",
                    (0, 0, 0), (sign, 0, 0), lim)
    chain += _link(n + "upper_arm", _cylinder(UPPER_ARM_RADIUS_M, UPPER_ARM_M,
                                              (0, 0, -UPPER_ARM_M / 2)), BODY_RGBA)
    chain += _joint(n + "humeral_rotation", n + "abduction_link", n + "upper_arm",
                    (0, 0, 0), (0, 0, -sign), lim)
    chain += _link(n + "forearm", _cylinder(FOREARM_RADIUS_M, FOREARM_M,
                                            (0, 0, -FOREARM_M / 2)), BODY_RGBA)
    chain += _joint(n + "elbow_flexion", n + "upper_arm", n + "forearm",
                    (0, 0, -UPPER_ARM_M), (0, -1, 0), lim)
    chain += _link(n + "wrist_link")
    chain += _joint(n + "wrist_flexion", n + "forearm", n + "wrist_link",
                    (0, 0, -FOREARM_M), (0, -1, 0), lim)
    chain += _link(n + "hand", _sphere(marker_radius_m, (0, 0, -MARKER_FROM_WRIST_M)),
                   marker_rgba)
    chain += _joint(n + "wrist_deviation", n + "wrist_link", n + "hand",
                    (0, 0, 0), (sign, 0, 0), lim)
    # A geometry-free link at the mitten's centre: the ground truth the vision is scored on.
    chain += _link(n + "hand_marker")
    chain += _fixed(n + "hand_marker_joint", n + "hand", n + "hand_marker",
                    (0, 0, -MARKER_FROM_WRIST_M))
    return chain


def _fmt(values: tuple[float, ...]) -> str:
    return " ".join(f"{v:.6g}" for v in values)


def _box(x: float, y: float, z: float, at: tuple[float, float, float]) -> tuple[str, tuple]:
    return f'<box size="{_fmt((x, y, z))}"/>', at


def _sphere(radius: float, at: tuple[float, float, float]) -> tuple[str, tuple]:
    return f'<sphere radius="{radius:.6g}"/>', at


def _cylinder(radius: float, length: float, at: tuple[float, float, float]) -> tuple[str, tuple]:
    return f'<cylinder radius="{radius:.6g}" length="{length:.6g}"/>', at


def _link(name: str, shape: tuple[str, tuple] | None = None,
          rgba: tuple[float, ...] = BODY_RGBA, collide: bool = True) -> list[str]:
    # Small masses keep PyBullet happy; Nico is posed kinematically, never simulated dynamically.
    lines = [f"  <link name={quoteattr(name)}>",
             '    <inertial><mass value="0.05"/>'
             '<inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>']
    if shape is not None:
        geometry, at = shape
        origin = f'<origin xyz="{_fmt(at)}" rpy="0 0 0"/>'
        lines.append(f"    <visual>{origin}<geometry>{geometry}</geometry>"
                     f'<material name={quoteattr(name + "_mat")}><color rgba="{_fmt(rgba)}"/>'
                     "</material></visual>")
        if collide:
            lines.append(f"    <collision>{origin}<geometry>{geometry}</geometry></collision>")
    lines.append("  </link>")
    return lines


def _joint(name: str, parent: str, child: str, xyz: tuple[float, ...], axis: tuple[float, ...],
           limits: dict[str, JointSpec]) -> list[str]:
    spec = limits[name]
    return [f'  <joint name={quoteattr(name)} type="revolute">',
            f'    <parent link={quoteattr(parent)}/><child link={quoteattr(child)}/>',
            f'    <origin xyz="{_fmt(xyz)}" rpy="0 0 0"/><axis xyz="{_fmt(axis)}"/>',
            f'    <limit lower="{spec.lower_rad:.6f}" upper="{spec.upper_rad:.6f}"'
            ' effort="5" velocity="3"/>',
            "  </joint>"]


def _fixed(name: str, parent: str, child: str, xyz: tuple[float, ...]) -> list[str]:
    return [f'  <joint name={quoteattr(name)} type="fixed">',
            f'    <parent link={quoteattr(parent)}/><child link={quoteattr(child)}/>',
            f'    <origin xyz="{_fmt(xyz)}" rpy="0 0 0"/>',
            "  </joint>"]
