"""Model zips and how far they are trusted.

An SB3 zip holds ``data`` (JSON whose spaces, schedules and policy class are cloudpickled into
it), ``policy.pth`` (the policy's ``state_dict``) and the optimizer's state. ``PPO.load``
unpickles ``data``'s parts, so a crafted zip runs its own code: load one only from a trusted
source. Here:

- ``evaluate`` reads a model weights-only (:func:`load_weights_only`): nothing in ``data`` is
  unpickled. The policy's class must be one of :data:`KNOWN_POLICIES`, named by its pickle's
  opcodes (read, never run); its keywords are the plain JSON copies SB3 writes beside each
  pickle, each checked; its spaces are the env's, checked against the JSON's; ``policy.pth`` is
  read by ``torch.load(weights_only=True)``, whose unpickler builds tensors and plain
  containers only, and must fit that architecture exactly. What stays trusted is torch's
  weights-only loader and the weights' values: a foreign model can search badly, not run code.
- ``train --resume`` needs ``PPO.load`` (the optimizer's state and schedules): it loads only a
  checkpoint the run itself wrote, whose sha256 it recorded in ``meta.json``
  (:func:`record_checkpoint`, :func:`verified_checkpoint`), and checks its layout against the
  run's config first (:func:`model_layout`).
"""

from __future__ import annotations

import base64
import binascii
import hashlib
import io
import json
import math
import pickletools
import zipfile
import zlib
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from gymnasium import spaces
from gymnasium.spaces.utils import flatdim

from subsearch_env.atomic import write_text
from subsearch_env.config import ConfigError

__all__ = [
    "KNOWN_POLICIES",
    "ModelFileError",
    "ModelLayout",
    "WeightsOnlyModel",
    "load_weights_only",
    "model_layout",
    "read_meta",
    "record_checkpoint",
    "sha256_hex",
    "verified_checkpoint",
]

# a policy class as a pickle names it (module.name) -> its name; the caller of
# load_weights_only gives the classes (agents.train holds one, and imports this module)
KNOWN_POLICIES = {
    "stable_baselines3.common.policies.ActorCriticPolicy": "ActorCriticPolicy",
    "agents.train.WaypointPolicy": "WaypointPolicy",
    "agents.cells.CellPolicy": "CellPolicy",
}
# activation_fn as SB3's JSON writes it (str of the class)
_ACTIVATION_NAMES = ("Tanh", "ReLU", "LeakyReLU", "ELU", "SiLU", "GELU", "Sigmoid")
# keywords whose meaning is checked here; any other makes a layout this loader cannot verify
_POLICY_KWARGS = frozenset({"net_arch", "activation_fn", "log_std_init", "ortho_init", "cells"})
_MAX_LAYER_WIDTH = 8192
_MAX_LAYERS = 32
_MAX_DATA_BYTES = 64 * 2**20
_MAX_WEIGHTS_BYTES = 2**30
_PICKLE_STRINGS = frozenset({"SHORT_BINUNICODE", "BINUNICODE", "UNICODE"})
_PICKLE_FRAMING = frozenset({"PROTO", "FRAME", "MEMOIZE", "PUT", "BINPUT", "LONG_BINPUT", "STOP"})


class ModelFileError(ConfigError):
    """A model file that cannot be read, or whose layout cannot be verified."""


def sha256_hex(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


@dataclass(frozen=True)
class ModelLayout:
    """What a model zip's ``data`` declares, read without unpickling anything."""

    policy_class: str  # a value of KNOWN_POLICIES
    policy_kwargs: dict[str, Any]  # the plain-JSON keywords, checked (activation_fn a name)
    observation_space: dict[str, Any]  # the JSON copy of the space
    action_space: dict[str, Any]
    num_timesteps: int


def _member(archive: zipfile.ZipFile, name: str, limit: int, where: str) -> bytes:
    try:
        info = archive.getinfo(name)
    except KeyError:
        raise ModelFileError(
            f"{where}: not a stable-baselines3 PPO model file (no {name!r} in it)"
        ) from None
    if info.file_size > limit:
        raise ModelFileError(f"{where}: {name} is {info.file_size:,} bytes, over {limit:,}")
    return archive.read(info)


def _open_zip(blob: bytes, where: str) -> zipfile.ZipFile:
    try:
        return zipfile.ZipFile(io.BytesIO(blob))
    except (zipfile.BadZipFile, OSError, ValueError, EOFError):
        raise ModelFileError(
            f"{where}: not a stable-baselines3 PPO model file (not a zip archive)"
        ) from None


def _class_reference(serialized: Any, where: str) -> str:
    """The module.name a pickle of a class refers to, read from its opcodes (not run)."""
    try:
        raw = base64.b64decode(str(serialized), validate=True)
        ops = list(pickletools.genops(raw))
    except (binascii.Error, ValueError, EOFError):
        raise ModelFileError(f"{where}: policy_class: not a readable pickle") from None
    strings: list[str] = []
    reference: tuple[str, str] | None = None
    for op, arg, _ in ops:
        if op.name in _PICKLE_STRINGS:
            strings.append(str(arg))
        elif op.name == "STACK_GLOBAL" and reference is None and len(strings) == 2:
            reference = (strings[0], strings[1])
        elif op.name == "GLOBAL" and reference is None and not strings:
            module, _, name = str(arg).partition(" ")
            reference = (module, name)
        elif op.name not in _PICKLE_FRAMING:
            reference = None  # anything beyond naming one class
            break
    if reference is None:
        raise ModelFileError(f"{where}: policy_class: not a plain reference to a policy class")
    return ".".join(reference)


def _plain(entry: Any) -> dict[str, Any]:
    """A ``data`` entry's JSON copy: SB3 writes a pickle with plain copies of its fields."""
    if not isinstance(entry, dict):
        return {}
    return {k: v for k, v in entry.items() if k not in (":type:", ":serialized:")}


def _layers(value: Any, where: str) -> None:
    ok = (
        isinstance(value, list)
        and len(value) <= _MAX_LAYERS
        and all(type(w) is int and 1 <= w <= _MAX_LAYER_WIDTH for w in value)
    )
    if not ok:
        raise ModelFileError(
            f"{where}: policy_kwargs.net_arch = {value!r}: must list at most {_MAX_LAYERS} "
            f"layer widths, integers in [1, {_MAX_LAYER_WIDTH}]"
        )


def _checked_kwargs(kwargs: dict[str, Any], policy_class: str, where: str) -> dict[str, Any]:
    unknown = sorted(set(kwargs) - _POLICY_KWARGS)
    if unknown:
        raise ModelFileError(
            f"{where}: policy_kwargs {unknown}: not keywords the weights-only loader can verify "
            f"(it knows {sorted(_POLICY_KWARGS)})"
        )
    if "net_arch" in kwargs:
        arch = kwargs["net_arch"]
        if isinstance(arch, dict) and set(arch) <= {"pi", "vf"}:
            for layers in arch.values():
                _layers(layers, where)
        else:
            _layers(arch, where)
    if "activation_fn" in kwargs:
        names = {f"<class 'torch.nn.modules.activation.{n}'>": n for n in _ACTIVATION_NAMES}
        if kwargs["activation_fn"] not in names:
            raise ModelFileError(
                f"{where}: policy_kwargs.activation_fn = {kwargs['activation_fn']!r}: not one of "
                f"torch.nn's {', '.join(_ACTIVATION_NAMES)}"
            )
        kwargs = {**kwargs, "activation_fn": names[kwargs["activation_fn"]]}
    log_std = kwargs.get("log_std_init", 0.0)
    if type(log_std) not in (int, float) or not math.isfinite(log_std):
        raise ModelFileError(f"{where}: policy_kwargs.log_std_init = {log_std!r}: not a number")
    if type(kwargs.get("ortho_init", True)) is not bool:
        raise ModelFileError(f"{where}: policy_kwargs.ortho_init: not true or false")
    if (policy_class == "CellPolicy") != isinstance(kwargs.get("cells"), dict):
        raise ModelFileError(
            f"{where}: policy_kwargs.cells: a cell policy needs its cells, no other policy has them"
        )
    return kwargs


def model_layout(blob: bytes, where: str) -> ModelLayout:
    """What the zip ``blob`` (named ``where`` in errors) declares, unpickling nothing."""
    with _open_zip(blob, where) as archive:
        try:
            text = _member(archive, "data", _MAX_DATA_BYTES, where)
            data = json.loads(text.decode())
        except (zipfile.BadZipFile, zlib.error, OSError, EOFError, ValueError) as exc:
            if isinstance(exc, ModelFileError):
                raise
            raise ModelFileError(f"{where}: data: unreadable ({exc})") from None
    if not isinstance(data, dict):
        raise ModelFileError(f"{where}: data: not a JSON object")
    entry = data.get("policy_class")
    if not isinstance(entry, dict) or ":serialized:" not in entry:
        raise ModelFileError(f"{where}: data: no policy_class")
    reference = _class_reference(entry[":serialized:"], where)
    if reference not in KNOWN_POLICIES:
        raise ModelFileError(
            f"{where}: policy class {reference}: not one of this project's "
            f"({', '.join(KNOWN_POLICIES)})"
        )
    policy_class = KNOWN_POLICIES[reference]
    if data.get("use_sde", False) is not False:
        raise ModelFileError(f"{where}: use_sde: state-dependent exploration is not supported")
    kwargs = data.get("policy_kwargs", {})
    if isinstance(kwargs, dict) and ":serialized:" in kwargs:
        kwargs = _plain(kwargs)
    if not isinstance(kwargs, dict):
        raise ModelFileError(f"{where}: data: policy_kwargs is not a mapping")
    steps = data.get("num_timesteps")
    if type(steps) is not int or steps < 0:
        raise ModelFileError(f"{where}: data: num_timesteps = {steps!r}: not a step count")
    return ModelLayout(
        policy_class=policy_class,
        policy_kwargs=_checked_kwargs(kwargs, policy_class, where),
        observation_space=_plain(data.get("observation_space")),
        action_space=_plain(data.get("action_space")),
        num_timesteps=steps,
    )


def _describe(space: dict[str, Any]) -> str:
    kind = space.get("n") and f"Discrete({space['n']})"
    return kind or f"Box(shape={tuple(space.get('_shape') or ())}, dtype={space.get('dtype')})"


def _same_space(declared: dict[str, Any], space: spaces.Space) -> bool:
    """Whether ``data``'s JSON copy of a space describes ``space`` (what predict depends on)."""
    if isinstance(space, spaces.Discrete):
        return declared.get("n") == str(space.n) and declared.get("start") == str(space.start)
    if isinstance(space, spaces.Box):
        same = declared.get("_shape") == list(space.shape) and declared.get("dtype") == str(
            space.dtype
        )
        return same and "n" not in declared
    return False


def _describe_space(space: spaces.Space) -> str:
    """A space as :func:`_describe` writes a declared one: one line, never its bounds."""
    if isinstance(space, spaces.Discrete):
        return f"Discrete({space.n})"
    shape = getattr(space, "shape", None)
    return f"{type(space).__name__}(shape={tuple(shape or ())}, dtype={space.dtype})"


def _check_space(what: str, declared: dict[str, Any], space: spaces.Space, name: str) -> None:
    if not _same_space(declared, space):
        raise ModelFileError(
            f"policy {name!r}: incompatible with this env: the model's {what} space is "
            f"{_describe(declared)}, the env's {_describe_space(space)}"
        )


def _check_bounds(declared: dict[str, Any], space: spaces.Space, name: str) -> None:
    """A Box action space's bounds clip predict's actions: the model's must be the env's."""
    if not isinstance(space, spaces.Box):
        return
    for key, bound in (("low", space.low), ("high", space.high)):
        if declared.get(key) != str(bound):
            raise ModelFileError(
                f"policy {name!r}: incompatible with this env: the model's action {key} is "
                f"{declared.get(key)}, the env's {bound}"
            )


class WeightsOnlyModel:
    """A policy read weights-only, with SB3's model face: ``predict``, ``policy``, spaces."""

    def __init__(self, policy: Any, num_timesteps: int) -> None:
        self.policy = policy
        self.observation_space = policy.observation_space
        self.action_space = policy.action_space
        self.num_timesteps = num_timesteps

    def predict(
        self,
        observation: np.ndarray,
        state: Any = None,
        episode_start: np.ndarray | None = None,
        deterministic: bool = False,
    ) -> tuple[np.ndarray, Any]:
        # SB3's BaseAlgorithm.predict is exactly this
        return self.policy.predict(observation, state, episode_start, deterministic)


def _state_dict(archive: zipfile.ZipFile, where: str) -> dict[str, Any]:
    import torch

    blob = _member(archive, "policy.pth", _MAX_WEIGHTS_BYTES, where)
    try:
        state = torch.load(io.BytesIO(blob), map_location="cpu", weights_only=True)
    except Exception as exc:  # torch reports a bad or unsafe file by many types
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise ModelFileError(
            f"{where}: policy.pth: not a weights-only state_dict ({first})"
        ) from None
    if not isinstance(state, dict) or not all(
        isinstance(k, str) and isinstance(v, torch.Tensor) for k, v in state.items()
    ):
        raise ModelFileError(f"{where}: policy.pth: not a state_dict of named tensors")
    for key, tensor in state.items():
        if tensor.is_floating_point() and not bool(torch.isfinite(tensor).all()):
            raise ModelFileError(f"{where}: policy.pth: {key} holds non-finite weights")
    return state


def _constant_lr(_: float) -> float:
    return 0.0  # the optimizer SB3 builds with the policy is never stepped here


def load_weights_only(
    path: str | Path,
    observation_space: spaces.Space,
    action_space: spaces.Space,
    policy_classes: Mapping[str, type],
    cells: dict[str, Any] | None = None,
    name: str | None = None,
) -> WeightsOnlyModel:
    """The policy of the model zip ``path``, built from this project's classes and the env's
    spaces, its weights loaded weights-only (module docstring); nothing in it is unpickled.

    ``action_space`` is the env's (what ``predict`` returns); ``policy_classes`` maps each
    name of :data:`KNOWN_POLICIES`' values to its class; ``cells`` a cell policy's
    :class:`~agents.cells.CellGeometry` as a dict (default: the one saved with the model).
    ``name`` names the policy in errors (default: ``path``).
    """
    import torch

    path = Path(path)
    name = name or str(path)
    try:
        blob = path.read_bytes()
    except OSError as exc:
        raise ModelFileError(
            f"policy {name!r}: cannot read {str(path)!r} ({exc.strerror})"
        ) from None
    layout = model_layout(blob, f"policy {name!r}")
    kwargs = dict(layout.policy_kwargs)
    if "activation_fn" in kwargs:
        kwargs["activation_fn"] = getattr(torch.nn, kwargs["activation_fn"])
    cls = policy_classes[layout.policy_class]
    _check_space("observation", layout.observation_space, observation_space, name)
    own_actions = action_space
    if layout.policy_class == "CellPolicy":
        from .cells import CellGeometry

        saved = kwargs["cells"]
        kwargs["cells"] = cells if cells is not None else _saved_cells(saved, name)
        geometry = CellGeometry(**kwargs["cells"])
        own_actions = spaces.Discrete(geometry.n_actions)
    if layout.policy_class != "ActorCriticPolicy":  # predict speaks velocity commands
        _check_space("action", {"_shape": [2], "dtype": "float32"}, action_space, name)
    _check_space("action", layout.action_space, own_actions, name)
    _check_bounds(layout.action_space, own_actions, name)
    with _open_zip(blob, f"policy {name!r}") as archive:
        try:
            state = _state_dict(archive, f"policy {name!r}")
        except (zipfile.BadZipFile, zlib.error, OSError, EOFError) as exc:
            raise ModelFileError(f"policy {name!r}: policy.pth: unreadable ({exc})") from None
    held = sum(t.numel() for t in state.values())
    needed = _hidden_weights(kwargs.get("net_arch", [64, 64]), flatdim(observation_space))
    if needed > held:  # checked before building it: a crafted net_arch could ask for terabytes
        raise ModelFileError(
            f"policy {name!r}: policy.pth holds {held:,} numbers, its net_arch needs at least "
            f"{needed:,}: it does not fit the architecture its data declares"
        )
    policy = cls(observation_space, own_actions, _constant_lr, use_sde=False, **kwargs)
    _check_fit(policy.state_dict(), state, name)
    policy.load_state_dict(state, strict=True)
    policy.set_training_mode(False)
    return WeightsOnlyModel(policy, layout.num_timesteps)


def _hidden_weights(net_arch: Any, inputs: int) -> int:
    """The weights and biases of the hidden layers of ``net_arch`` (policy and value nets)."""
    chains = (
        [net_arch.get("pi", []), net_arch.get("vf", [])]
        if isinstance(net_arch, dict)
        else [
            net_arch,
            net_arch,
        ]
    )
    total = 0
    for widths in chains:
        previous = inputs
        for width in widths:
            total += (previous + 1) * width
            previous = width
    return total


def _saved_cells(saved: dict[str, Any], name: str) -> dict[str, Any]:
    """A cell policy's saved geometry, checked (JSON writes its tuples as lists)."""
    from dataclasses import fields

    from .cells import CellGeometry

    names = [f.name for f in fields(CellGeometry)]
    if sorted(saved) != sorted(names):
        raise ModelFileError(f"policy {name!r}: policy_kwargs.cells: not a cell geometry")
    out = dict(saved)
    for key in ("block_x", "block_y"):
        if not isinstance(saved[key], list) or not all(type(b) is int for b in saved[key]):
            raise ModelFileError(f"policy {name!r}: policy_kwargs.cells.{key}: not block edges")
        out[key] = tuple(saved[key])
    for key in set(names) - {"block_x", "block_y", "window_cells"}:
        if type(saved[key]) not in (int, float) or not math.isfinite(saved[key]):
            raise ModelFileError(f"policy {name!r}: policy_kwargs.cells.{key}: not a number")
    if type(saved["window_cells"]) is not int or not 1 <= saved["window_cells"] <= 255:
        raise ModelFileError(f"policy {name!r}: policy_kwargs.cells.window_cells: out of range")
    return out


def _check_fit(expected: dict[str, Any], state: dict[str, Any], name: str) -> None:
    """The weights must be exactly the architecture's: same names, same shapes."""
    missing = sorted(set(expected) - set(state))
    extra = sorted(set(state) - set(expected))
    shapes = [
        f"{k} {tuple(state[k].shape)} (needs {tuple(v.shape)})"
        for k, v in expected.items()
        if k in state and state[k].shape != v.shape
    ]
    problems = [
        *([f"missing {', '.join(missing[:3])}"] if missing else []),
        *([f"unexpected {', '.join(extra[:3])}"] if extra else []),
        *shapes[:3],
    ]
    if problems:
        raise ModelFileError(
            f"policy {name!r}: policy.pth does not fit the architecture its data declares: "
            + "; ".join(problems)
        )


# --- checkpoints a run wrote: their sha256 in meta.json ----------------------------------------

CHECKPOINTS_KEY = "checkpoints"  # meta.json: checkpoint file name -> sha256 of its bytes


def read_meta(path: Path) -> dict[str, Any]:
    """A run's ``meta.json`` ({} if there is none yet); a corrupt one is a ConfigError."""
    if not path.is_file():
        return {}
    try:
        meta = json.loads(path.read_bytes().decode())
    except (UnicodeDecodeError, ValueError, RecursionError) as exc:  # RecursionError: [[[[...
        raise ConfigError(f"{path}: corrupt run record, not valid JSON ({exc})") from None
    except OSError as exc:
        raise ConfigError(f"{path}: cannot read ({exc.strerror})") from None
    records = meta.get(CHECKPOINTS_KEY, {}) if isinstance(meta, dict) else None
    if not isinstance(meta, dict) or not isinstance(meta.get("segments", []), list):
        raise ConfigError(f"{path}: corrupt run record, not a run's meta.json")
    if not isinstance(records, dict) or not all(isinstance(v, str) for v in records.values()):
        raise ConfigError(f"{path}: corrupt run record: {CHECKPOINTS_KEY} is not name -> sha256")
    return meta


def _write_json_atomic(path: Path, value: Any) -> None:
    write_text(path, json.dumps(value, indent=1) + "\n")


def record_checkpoint(meta_path: Path, name: str, digest: str, keep: list[str]) -> None:
    """Record checkpoint ``name``'s sha256 in ``meta.json``; forget those not in ``keep``."""
    meta = read_meta(meta_path)
    records = {k: v for k, v in meta.get(CHECKPOINTS_KEY, {}).items() if k in keep}
    records[name] = digest
    meta[CHECKPOINTS_KEY] = records
    _write_json_atomic(meta_path, meta)


def verified_checkpoint(path: Path, meta_path: Path) -> bytes:
    """The bytes of checkpoint ``path`` if ``meta.json`` records them as the run's own."""
    records = read_meta(meta_path).get(CHECKPOINTS_KEY, {})
    if path.name not in records:
        raise ConfigError(
            f"{path}: not a checkpoint this run wrote (not recorded in {meta_path.name}); "
            "refusing to load it: model zips are pickles that can run code"
        )
    try:
        blob = path.read_bytes()
    except OSError as exc:
        raise ConfigError(f"{path}: cannot read ({exc.strerror})") from None
    if sha256_hex(blob) != records[path.name]:
        raise ConfigError(
            f"{path}: its sha256 is not the one this run recorded in {meta_path.name} "
            f"({len(blob):,} bytes: truncated, corrupt or replaced); refusing to load it"
        )
    return blob
