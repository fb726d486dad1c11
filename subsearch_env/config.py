"""Frozen, validated config dataclasses and their 1:1 mapping from YAML.

Every config class in the project derives from :class:`Config`. Constructing one (from Python or
from YAML) validates each field against its declared type and range, so an invalid config can
never exist. Errors are :class:`ConfigError` and name the dotted field path and the allowed
range, e.g. ``submersible.mass_kg = -1.0: must be > 0``.
"""

from __future__ import annotations

import dataclasses
import math
import types
import typing
from collections.abc import Mapping
from pathlib import Path
from typing import Any, ClassVar, Literal, TypeVar, Union, get_args, get_origin

import numpy as np
import yaml

__all__ = ["Config", "ConfigError", "bounded", "from_mapping", "load_yaml", "to_mapping"]

C = TypeVar("C", bound="Config")

# Integer fields hold what numpy and the compiled code hold: a signed 64-bit integer.
INT_MIN, INT_MAX = -(2**63), 2**63 - 1
# Configs nest a few levels (a frozen suite's instances, the deepest, 7): a YAML nested deeper
# is not a config, and deep enough it would overflow a recursive parser.
MAX_YAML_DEPTH = 32
_SHOWN_CHARS = 120  # a value quoted in an error is cut to this many characters


class ConfigError(ValueError):
    """A config value is missing, unknown, of the wrong type or out of range."""


@dataclasses.dataclass(frozen=True)
class _Bounds:
    ge: float | None = None
    gt: float | None = None
    le: float | None = None
    lt: float | None = None

    def check(self, value: float) -> str | None:
        if self.ge is not None and not value >= self.ge:
            return f"must be >= {self.ge}"
        if self.gt is not None and not value > self.gt:
            return f"must be > {self.gt}"
        if self.le is not None and not value <= self.le:
            return f"must be <= {self.le}"
        if self.lt is not None and not value < self.lt:
            return f"must be < {self.lt}"
        return None


def bounded(
    default: Any = dataclasses.MISSING,
    *,
    ge: float | None = None,
    gt: float | None = None,
    le: float | None = None,
    lt: float | None = None,
    default_factory: Any = dataclasses.MISSING,
) -> Any:
    """A dataclass field whose numbers (or each number of a tuple) must lie in the given range."""
    return dataclasses.field(
        default=default,
        default_factory=default_factory,
        metadata={"bounds": _Bounds(ge=ge, gt=gt, le=le, lt=lt)},
    )


def _shown(value: Any) -> str:
    """``repr(value)`` for an error message, kept short: a 400-digit integer or a long list
    would otherwise make the one line of the message a page."""
    if isinstance(value, (int, np.integer)) and not isinstance(value, (bool, np.bool_)):
        bits = abs(int(value)).bit_length()
        if bits > 13_000:  # past Python's 4,300 digits of int -> str
            return f"an integer of about {int(bits * math.log10(2)) + 1} digits"
        if bits > 64:
            sign, digits = "-" if value < 0 else "", str(abs(int(value)))
            return f"{sign}{digits[:6]}...{digits[-3:]} ({len(digits)} digits)"
    text = repr(value)
    return text if len(text) <= _SHOWN_CHARS else f"{text[: _SHOWN_CHARS - 3]}..."


def _type_name(tp: Any) -> str:
    return getattr(tp, "__name__", None) or str(tp).replace("typing.", "")


class Config:
    """Base of all config dataclasses: validates every field on construction."""

    _hints: ClassVar[dict[type, dict[str, Any]]] = {}

    @classmethod
    def _field_types(cls) -> dict[str, Any]:
        if cls not in Config._hints:
            Config._hints[cls] = typing.get_type_hints(cls)
        return Config._hints[cls]

    def __post_init__(self) -> None:
        hints = self._field_types()
        for f in dataclasses.fields(self):  # type: ignore[arg-type]
            value = _coerce(getattr(self, f.name), hints[f.name], f.name)
            bounds = f.metadata.get("bounds")
            if bounds is not None:
                numbers = value if isinstance(value, tuple) else (value,)
                for number in numbers:
                    if number is not None and (problem := bounds.check(number)):
                        raise ConfigError(f"{f.name} = {_shown(value)}: {problem}")
            object.__setattr__(self, f.name, value)
        self.validate()

    def validate(self) -> None:
        """Cross-field checks; subclasses raise ConfigError naming the fields."""

    def replace(self: C, **changes: Any) -> C:
        """A copy with some fields changed (validated again)."""
        return dataclasses.replace(self, **changes)  # type: ignore[type-var]


def _coerce(value: Any, tp: Any, name: str) -> Any:
    """Check ``value`` against ``tp``; convert only lossless cases (int -> float, list -> tuple)."""
    origin = get_origin(tp)
    if origin in (Union, types.UnionType):
        options = get_args(tp)
        if value is None and type(None) in options:
            return None
        errors = []
        for option in options:
            if option is type(None):
                continue
            try:
                return _coerce(value, option, name)
            except ConfigError as exc:
                errors.append(str(exc))
        raise ConfigError(
            errors[0] if len(errors) == 1 else f"{name} = {_shown(value)}: {'; '.join(errors)}"
        )
    if origin is Literal:
        if value not in get_args(tp):
            allowed = ", ".join(repr(a) for a in get_args(tp))
            raise ConfigError(f"{name} = {_shown(value)}: must be one of {allowed}")
        return value
    if origin is tuple:
        if not isinstance(value, (list, tuple)):
            raise ConfigError(f"{name} = {_shown(value)}: must be a list")
        args = get_args(tp)
        if len(args) == 2 and args[1] is Ellipsis:
            return tuple(_coerce(v, args[0], f"{name}[{i}]") for i, v in enumerate(value))
        if len(value) != len(args):
            raise ConfigError(f"{name} = {_shown(value)}: must have exactly {len(args)} entries")
        return tuple(_coerce(v, a, f"{name}[{i}]") for i, (v, a) in enumerate(zip(value, args)))
    if isinstance(tp, type) and issubclass(tp, Config):
        if isinstance(value, tp):
            return value
        if isinstance(value, Mapping):
            return from_mapping(tp, value, name)
        raise ConfigError(f"{name} = {_shown(value)}: must be a mapping of {tp.__name__} fields")
    if tp is float:
        # numpy's numbers are accepted as Python's: a float64 is a float, an int64 an int
        if isinstance(value, (bool, np.bool_)) or not isinstance(
            value, (int, float, np.integer, np.floating)
        ):
            raise ConfigError(f"{name} = {_shown(value)}: must be a number")
        try:
            number = float(value)
        except OverflowError:  # an integer beyond a float's range
            raise ConfigError(
                f"{name} = {_shown(value)}: must be finite (beyond a float's range, 1.8e308)"
            ) from None
        if not math.isfinite(number):
            raise ConfigError(f"{name} = {_shown(value)}: must be finite")
        return number
    if tp is int:
        if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
            raise ConfigError(f"{name} = {_shown(value)}: must be an integer")
        if not INT_MIN <= value <= INT_MAX:
            raise ConfigError(
                f"{name} = {_shown(value)}: must be an integer in [-2**63, 2**63 - 1]"
            )
        return int(value)
    if tp is bool:
        if not isinstance(value, (bool, np.bool_)):
            raise ConfigError(f"{name} = {_shown(value)}: must be true or false")
        return bool(value)
    if tp is str:
        if not isinstance(value, str):
            raise ConfigError(f"{name} = {_shown(value)}: must be a string")
        return value
    raise TypeError(f"unsupported config field type {_type_name(tp)} for {name}")


def from_mapping(cls: type[C], data: Mapping[str, Any], path: str = "") -> C:
    """Build ``cls`` from a mapping; unknown or missing keys and bad values raise ConfigError."""
    prefix = f"{path}." if path else ""
    if not isinstance(data, Mapping):
        raise ConfigError(f"{path or cls.__name__}: must be a mapping, got {type(data).__name__}")
    fields = {f.name: f for f in dataclasses.fields(cls)}  # type: ignore[arg-type]
    allowed = ", ".join(sorted(fields))
    # YAML reads ``1:`` or ``true:`` as a number or a flag, which no field is named
    unnamed = [key for key in data if not isinstance(key, str)]
    if unnamed:
        raise ConfigError(
            f"{prefix}{_shown(unnamed[0])}: a key must be a field name, not the "
            f"{type(unnamed[0]).__name__} {_shown(unnamed[0])} (allowed: {allowed})"
        )
    unknown = sorted(set(data) - set(fields))
    if unknown:
        key = unknown[0] if len(unknown[0]) <= _SHOWN_CHARS else unknown[0][:_SHOWN_CHARS] + "..."
        raise ConfigError(f"{prefix}{key}: unknown key (allowed: {allowed})")
    hints = cls._field_types()
    kwargs = {}
    for key, value in data.items():
        tp = hints[key]
        sub = f"{prefix}{key}"
        kwargs[key] = _coerce_nested(value, tp, sub)
    try:
        return cls(**kwargs)
    except ConfigError as exc:
        message = str(exc)
        raise ConfigError(message if message.startswith(prefix) else prefix + message) from None
    except TypeError as exc:  # a required field is missing
        raise ConfigError(f"{path or cls.__name__}: {exc}") from None


def _coerce_nested(value: Any, tp: Any, path: str) -> Any:
    """Turn mappings (and lists of mappings) into their Config classes, keeping the full path."""
    if isinstance(tp, type) and issubclass(tp, Config) and isinstance(value, Mapping):
        return from_mapping(tp, value, path)
    if get_origin(tp) is tuple and isinstance(value, (list, tuple)):
        args = get_args(tp)
        item_type = args[0] if len(args) == 2 and args[1] is Ellipsis else None
        if isinstance(item_type, type) and issubclass(item_type, Config):
            return tuple(_coerce_nested(v, item_type, f"{path}[{i}]") for i, v in enumerate(value))
    if get_origin(tp) in (Union, types.UnionType):
        for option in get_args(tp):
            if (
                isinstance(option, type)
                and issubclass(option, Config)
                and isinstance(value, Mapping)
            ):
                return from_mapping(option, value, path)
    return value


def to_mapping(config: Config) -> dict[str, Any]:
    """The plain-data form of a config (lists for tuples), the inverse of :func:`from_mapping`."""

    def plain(value: Any) -> Any:
        if isinstance(value, Config):
            return {f.name: plain(getattr(value, f.name)) for f in dataclasses.fields(value)}  # type: ignore[arg-type]
        if isinstance(value, tuple):
            return [plain(v) for v in value]
        return value

    return plain(config)


class _DuplicateKey(Exception):
    def __init__(self, key: Any, line: int, first_line: int) -> None:
        super().__init__(key, line, first_line)
        self.key, self.line, self.first_line = key, line, first_line


# libyaml's parser where PyYAML has it: the pure-Python one recurses a level a nesting (a
# deep file overflows the stack) and takes seconds over a few thousand brackets; libyaml
# stops at 1000 levels at once. Both build the same values (the constructor is Python's).
_SafeLoader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class _UniqueKeyLoader(_SafeLoader):  # type: ignore[misc,valid-type]
    """``safe_load`` that refuses a key given twice in one mapping (YAML keeps the last one
    silently). Keys merged in by ``<<`` may still be overridden, as YAML means them to be."""

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict[Any, Any]:
        first: dict[Any, int] = {}
        for key_node, _ in node.value:
            if key_node.tag == "tag:yaml.org,2002:merge":
                continue
            key = self.construct_object(key_node, deep=True)
            line = key_node.start_mark.line + 1
            try:
                if key in first:
                    raise _DuplicateKey(key, line, first[key])
                first[key] = line
            except TypeError:  # an unhashable key: the constructor reports it
                pass
        return super().construct_mapping(node, deep)


def _yaml_error(exc: yaml.YAMLError, too_deep: str) -> str:
    """PyYAML's error on one line: where, then what (its own text spans several lines)."""
    mark = getattr(exc, "problem_mark", None)
    problem = getattr(exc, "problem", None)
    if isinstance(exc, yaml.reader.ReaderError):
        return f"position {exc.position}: not valid YAML ({exc.reason})"
    if problem == "exceeded maximum nesting depth":  # libyaml's bound, 1000 levels
        return too_deep
    if mark is None or problem is None:
        return f"not valid YAML ({' '.join(str(exc).split())})"
    context = getattr(exc, "context", None)
    what = f"{context}, {problem}" if context else problem
    return f"line {mark.line + 1}, column {mark.column + 1}: not valid YAML ({what})"


def _yaml_depth(data: Any) -> int:
    """How deeply ``data`` nests lists and mappings, without recursion (a YAML alias may name
    a node many times; each is measured once). ValueError if an alias makes a node hold
    itself."""
    depth: dict[int, int] = {}
    on_path: set[int] = set()
    stack: list[tuple[Any, bool]] = [(data, False)]
    while stack:
        node, done = stack.pop()
        if not isinstance(node, (dict, list)):
            continue
        children = [
            c for c in (node.values() if isinstance(node, dict) else node)
            if isinstance(c, (dict, list))
        ]  # fmt: skip
        if done:
            on_path.discard(id(node))
            depth[id(node)] = 1 + max((depth[id(c)] for c in children), default=0)
            continue
        if id(node) in on_path:
            raise ValueError("an alias makes a node hold itself")
        if id(node) in depth:
            continue
        on_path.add(id(node))
        stack.append((node, True))
        stack.extend((c, False) for c in children if id(c) not in depth)
    return depth.get(id(data), 0)


def load_yaml(path: str | Path) -> Any:
    """Read a YAML file safely; a missing, unreadable, empty, malformed or too deeply nested
    file, one not UTF-8, or a mapping that repeats a key, raises ConfigError."""
    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"{path}: no such config file")
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise ConfigError(f"{path}: cannot read ({exc.strerror})") from None
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise ConfigError(
            f"{path}: not UTF-8 text (byte 0x{raw[exc.start]:02x} at offset {exc.start}); "
            "a config is a UTF-8 YAML file"
        ) from None
    too_deep = f"nested more than {MAX_YAML_DEPTH} levels deep; a config nests a few"
    try:
        data = yaml.load(text, Loader=_UniqueKeyLoader)  # noqa: S506 - a SafeLoader
    except _DuplicateKey as dup:
        raise ConfigError(
            f"{path}: line {dup.line}: duplicate key {_shown(dup.key)} (first at line "
            f"{dup.first_line}); each key may appear once"
        ) from None
    except yaml.YAMLError as exc:
        raise ConfigError(f"{path}: {_yaml_error(exc, too_deep)}") from None
    except RecursionError:  # the pure-Python parser, a few hundred levels deep
        raise ConfigError(f"{path}: {too_deep}") from None
    except (ValueError, OverflowError) as exc:  # a value PyYAML cannot build: 10**5000, 2020-13-01
        first = (str(exc).splitlines() or [type(exc).__name__])[0]
        raise ConfigError(f"{path}: not valid YAML ({first})") from None
    if data is None:
        raise ConfigError(f"{path}: empty file: a config must set its fields (no YAML in it)")
    try:
        depth = _yaml_depth(data)
    except ValueError as exc:
        raise ConfigError(f"{path}: {exc}; a config is a tree") from None
    if depth > MAX_YAML_DEPTH:
        raise ConfigError(f"{path}: {too_deep}")
    return data
