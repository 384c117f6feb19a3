"""MuJoCo models of the registered environments.

Gymnasium ships the same bodies as PGMORL (Xu et al. 2020) in local coordinates; PGMORL's
models differ in a handful of physical parameters only. Each environment names the MJCF it
starts from (``asset``: one of gymnasium's bundled files, or a file of its own) and the
changes it makes (``edit_model``, ``docs/environments.md`` "The models"), applied to the XML
tree before it is compiled, so the differences are explicit, reviewable and tested.
"""

from __future__ import annotations

import functools
import os
import xml.etree.ElementTree as ET

import mujoco

from peda.envs.registry import get_spec


def gymnasium_asset_path(name: str) -> str:
    """Absolute path of one of gymnasium's bundled MuJoCo XML files."""
    import gymnasium.envs.mujoco as gm

    path = os.path.join(os.path.dirname(gm.__file__), "assets", name)
    if not os.path.exists(path):
        raise FileNotFoundError(f"gymnasium asset {name!r} not found at {path}")
    return path


def asset_path(env_id: str) -> str:
    """Absolute path of the MJCF file ``env_id``'s model starts from."""
    asset = get_spec(env_id).asset
    if os.path.isabs(asset):
        if not os.path.exists(asset):
            raise FileNotFoundError(f"{env_id}: model file {asset} not found")
        return asset
    return gymnasium_asset_path(asset)


def model_xml(env_id: str) -> str:
    """The MJCF text of ``env_id``'s model, edited (see :func:`build_model`)."""
    return _edited_xml(env_id)[0]


@functools.lru_cache(maxsize=None)
def _edited_xml(env_id: str) -> tuple[str, float | None]:
    spec = get_spec(env_id)
    root = ET.parse(asset_path(env_id)).getroot()
    if spec.edit_model is not None:
        spec.edit_model(root)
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
