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

import yaml

__all__ = ["Config", "ConfigError", "bounded", "from_mapping", "load_yaml", "to_mapping"]

C = TypeVar("C", bound="Config")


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
                        raise ConfigError(f"{f.name} = {value!r}: {problem}")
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
            errors[0] if len(errors) == 1 else f"{name} = {value!r}: {'; '.join(errors)}"
        )
    if origin is Literal:
        if value not in get_args(tp):
            allowed = ", ".join(repr(a) for a in get_args(tp))
            raise ConfigError(f"{name} = {value!r}: must be one of {allowed}")
        return value
    if origin is tuple:
        if not isinstance(value, (list, tuple)):
            raise ConfigError(f"{name} = {value!r}: must be a list")
        args = get_args(tp)
        if len(args) == 2 and args[1] is Ellipsis:
            return tuple(_coerce(v, args[0], f"{name}[{i}]") for i, v in enumerate(value))
        if len(value) != len(args):
            raise ConfigError(f"{name} = {value!r}: must have exactly {len(args)} entries")
        return tuple(_coerce(v, a, f"{name}[{i}]") for i, (v, a) in enumerate(zip(value, args)))
    if isinstance(tp, type) and issubclass(tp, Config):
        if isinstance(value, tp):
            return value
        if isinstance(value, Mapping):
            return from_mapping(tp, value, name)
        raise ConfigError(f"{name} = {value!r}: must be a mapping of {tp.__name__} fields")
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(f"{name} = {value!r}: must be a number")
        if not math.isfinite(value):
            raise ConfigError(f"{name} = {value!r}: must be finite")
        return float(value)
    if tp is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"{name} = {value!r}: must be an integer")
        return value
    if tp is bool:
        if not isinstance(value, bool):
            raise ConfigError(f"{name} = {value!r}: must be true or false")
        return value
    if tp is str:
        if not isinstance(value, str):
            raise ConfigError(f"{name} = {value!r}: must be a string")
        return value
    raise TypeError(f"unsupported config field type {_type_name(tp)} for {name}")


def from_mapping(cls: type[C], data: Mapping[str, Any], path: str = "") -> C:
    """Build ``cls`` from a mapping; unknown or missing keys and bad values raise ConfigError."""
    prefix = f"{path}." if path else ""
    if not isinstance(data, Mapping):
        raise ConfigError(f"{path or cls.__name__}: must be a mapping, got {type(data).__name__}")
    fields = {f.name: f for f in dataclasses.fields(cls)}  # type: ignore[arg-type]
    unknown = sorted(set(data) - set(fields))
    if unknown:
        raise ConfigError(
            f"{prefix}{unknown[0]}: unknown key (allowed: {', '.join(sorted(fields))})"
        )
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


class _UniqueKeyLoader(yaml.SafeLoader):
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


def load_yaml(path: str | Path) -> Any:
    """Read a YAML file safely; a missing, empty or malformed file, or a mapping that repeats
    a key, raises ConfigError."""
    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"{path}: no such config file")
    try:
        data = yaml.load(path.read_text(), Loader=_UniqueKeyLoader)  # noqa: S506 - a SafeLoader
    except _DuplicateKey as dup:
        raise ConfigError(
            f"{path}: line {dup.line}: duplicate key {dup.key!r} (first at line "
            f"{dup.first_line}); each key may appear once"
        ) from None
    except yaml.YAMLError as exc:
        raise ConfigError(f"{path}: not valid YAML ({exc})") from None
    if data is None:
        raise ConfigError(f"{path}: empty file: a config must set its fields (no YAML in it)")
    return data
