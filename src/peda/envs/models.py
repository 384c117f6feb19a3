"""MuJoCo models of the six D4MORL environments.

Gymnasium ships the same bodies as PGMORL (Xu et al. 2020) in local coordinates; PGMORL's
models differ in a handful of physical parameters only. We start from gymnasium's bundled
MJCF and apply exactly those changes (the functions below, one per model), by editing the
XML tree before compiling it, so the differences are explicit, reviewable and tested.
"""

from __future__ import annotations

import functools
import os
import xml.etree.ElementTree as ET

import mujoco

#: The gymnasium asset each environment starts from (PGMORL's Walker2d is walker2d.xml, NOT
#: walker2d_v5.xml).
BASE_ASSETS = {
    "MO-Ant-v2": "ant.xml",
    "MO-HalfCheetah-v2": "half_cheetah.xml",
    "MO-Hopper-v2": "hopper.xml",
    "MO-Hopper-v3": "hopper.xml",
    "MO-Swimmer-v2": "swimmer.xml",
    "MO-Walker2d-v2": "walker2d.xml",
}


def gymnasium_asset_path(name: str) -> str:
    """Absolute path of one of gymnasium's bundled MuJoCo XML files."""
    import gymnasium.envs.mujoco as gm

    path = os.path.join(os.path.dirname(gm.__file__), "assets", name)
    if not os.path.exists(path):
        raise FileNotFoundError(f"gymnasium asset {name!r} not found at {path}")
    return path


def _hopper(root: ET.Element) -> None:
    # PGMORL hopper: damping 40 on the three leg hinges, no joint limits, wider control
    # ranges and a stronger foot motor.
    for name in ("thigh_joint", "leg_joint", "foot_joint"):
        joint = root.find(f".//joint[@name='{name}']")
        joint.set("damping", "40")
        joint.set("limited", "false")
        joint.attrib.pop("range", None)
    ranges = {"thigh_joint": ("-2 2", "200"), "leg_joint": ("-2 2", "200"), "foot_joint": ("-4 4", "300")}
    for motor in root.iter("motor"):
        if motor.get("joint") in ranges:
            ctrlrange, gear = ranges[motor.get("joint")]
            motor.set("ctrlrange", ctrlrange)
            motor.set("gear", gear)
    root.find("option").set("integrator", "RK4")
    root.find("option").set("timestep", "0.002")


def _walker2d(root: ET.Element) -> None:
    # PGMORL walker: default joint damping 3.0 and default geom density 1500. Joints that set
    # their own damping (the three root joints, damping 0) keep it, as in PGMORL's XML.
    default = root.find("default")
    default.find("joint").set("damping", "3.0")
    default.find("geom").set("density", "1500")


def _ant(root: ET.Element) -> None:
    for motor in root.iter("motor"):
        motor.set("gear", "100")


def _swimmer(root: ET.Element) -> None:
    for motor in root.iter("motor"):
        motor.set("gear", "300")
    # PGMORL's swimmer declared collision="predefined" with no pairs: nothing collides.
    for geom in root.iter("geom"):
        geom.set("contype", "0")
        geom.set("conaffinity", "0")


def _half_cheetah(root: ET.Element) -> None:
    """Physically identical to PGMORL's model: nothing to change."""


_EDITS = {
    "MO-Ant-v2": _ant,
    "MO-HalfCheetah-v2": _half_cheetah,
    "MO-Hopper-v2": _hopper,
    "MO-Hopper-v3": _hopper,
    "MO-Swimmer-v2": _swimmer,
    "MO-Walker2d-v2": _walker2d,
}


def model_xml(env_id: str) -> str:
    """The MJCF text of ``env_id``'s PGMORL-faithful model (see :func:`build_model`)."""
    if env_id not in BASE_ASSETS:
        from peda.envs.tasks import unknown_env_error

        raise unknown_env_error(env_id)
    return _edited_xml(env_id)[0]


@functools.lru_cache(maxsize=None)
def _edited_xml(env_id: str) -> tuple[str, float | None]:
    tree = ET.parse(gymnasium_asset_path(BASE_ASSETS[env_id]))
    root = tree.getroot()
    _EDITS[env_id](root)
    # MuJoCo 4 deprecates compiler/settotalmass (HalfCheetah: 14); applying it after
    # compilation with mj_setTotalmass gives bit-identical masses and inertias (checked in
    # tests) without the deprecation warning and its MUJOCO_LOG.TXT.
    total_mass = None
    compiler = root.find("compiler")
    if compiler is not None and "settotalmass" in compiler.attrib:
        total_mass = float(compiler.attrib.pop("settotalmass"))
    return ET.tostring(root, encoding="unicode"), total_mass


def build_model(env_id: str) -> mujoco.MjModel:
    """Compile a fresh ``MjModel`` for ``env_id`` (each caller gets its own copy)."""
    xml, total_mass = _edited_xml(env_id)
    model = mujoco.MjModel.from_xml_string(xml)
    if total_mass is not None:
        mujoco.mj_setTotalmass(model, total_mass)
        mujoco.mj_setConst(model, mujoco.MjData(model))
    return model
