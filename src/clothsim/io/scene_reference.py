"""The scene-file reference (docs/scenes.md), generated from the schema so that it cannot drift."""

import typing

from annotated_types import Ge, Gt, Le, Lt
from pydantic import BaseModel
from pydantic.fields import FieldInfo
from pydantic_core import PydanticUndefined

from clothsim.io.fabrics import FABRIC_ALIASES, measured_fabrics
from clothsim.io.schema import ColliderBase, ColliderSection, ForceSection, KeyframeSection, MeasureSection, Scene

_NAMES = {float: "number", int: "integer", str: "string", bool: "boolean"}
_BOUNDS = ((Gt, "gt", ">"), (Ge, "ge", ">="), (Lt, "lt", "<"), (Le, "le", "<="))


def scene_reference() -> str:
    """Return the Markdown reference of every scene key: type and range, default, meaning and unit."""
    lines = [
        "# Scene files",
        "",
        "Generated from `clothsim.io.schema` by `clothsim schema --markdown`; do not edit by hand.",
        "Units are SI (m, kg, s, N), angles in degrees; the world frame is right-handed with Z up. Any key",
        "can be overridden on the command line, e.g. `clothsim run SCENE --set solver.substeps=60` or",
        "`--set colliders[0].radius=0.3`.",
        "",
    ]
    lines += _table("Top level", Scene, "")
    for name, field in Scene.model_fields.items():
        if _is_section(field.annotation):
            lines += _nested(f"[{name}]", field.annotation, f"{name}.")
    lines += _table("[[colliders]], every type", ColliderBase, "colliders[k].")
    lines += _table("[[colliders]] keyframes", KeyframeSection, "colliders[k].keyframes[j].")
    common = set(ColliderBase.model_fields)
    for member in _members(ColliderSection):
        lines += _table(f'[[colliders]] type = "{_tag(member)}"', member, "colliders[k].", skip=common)
    for member in _members(MeasureSection):
        lines += _table(f'[[measurements]] type = "{_tag(member)}"', member, "measurements[k].")
    lines += _presets()
    for member in _members(ForceSection):
        lines += _table(f'[[forces]] type = "{_tag(member)}"', member, "forces[k].")
        for name, field in member.model_fields.items():
            section = _optional_section(field.annotation)
            if section is not None:
                lines += _table(f'[[forces]] type = "{_tag(member)}", {name}', section, f"forces[k].{name}.")
    return "\n".join(lines).rstrip() + "\n"


def _nested(title: str, model: type[BaseModel], prefix: str) -> list[str]:
    lines = _table(title, model, prefix)
    for name, field in model.model_fields.items():
        section = field.annotation if _is_section(field.annotation) else _optional_section(field.annotation)
        if section is not None:
            lines += _nested(f"[{prefix}{name}]", section, f"{prefix}{name}.")
    return lines


def _presets() -> list[str]:
    rows = ["## Material presets", "", "`material.preset` takes a measured fabric (Wang, O'Brien, Ramamoorthi 2011) "
            "or a plain word for one.", "", "| preset | density [kg/m^2] | bending length warp / weft [mm] | "
            "stands for |", "|---|---|---|---|"]  # fmt: skip
    fabrics = measured_fabrics()
    for name, fabric in fabrics.items():
        lengths = f"{fabric.bending_length('warp') * 1e3:.1f} / {fabric.bending_length('weft') * 1e3:.1f}"
        rows.append(f"| `{name}` | {fabric.density:g} | {lengths} | measured |")
    for alias in FABRIC_ALIASES:
        rows.append(f"| `{alias.name}` | | | `{alias.fabric}`: {alias.reason} |")
    return rows + [""]


def _table(title: str, model: type[BaseModel], prefix: str, *, skip: set[str] = frozenset()) -> list[str]:
    rows = [f"## {title}", "", "| key | type | default | meaning |", "|---|---|---|---|"]
    for name, field in model.model_fields.items():
        if name == "type" or name in skip or _is_section(field.annotation) or _optional_section(field.annotation):
            continue
        rows.append(f"| `{prefix}{name}` | {_type(field.annotation, field.metadata)} | {_default(field)} | "
                    f"{field.description or ''} |")  # fmt: skip
    return rows + [""]


def _is_section(annotation) -> bool:
    return isinstance(annotation, type) and issubclass(annotation, BaseModel)


def _optional_section(annotation) -> type[BaseModel] | None:
    return next((arg for arg in typing.get_args(annotation) if _is_section(arg)), None)


def _members(union) -> list[type[BaseModel]]:
    return list(typing.get_args(typing.get_args(union)[0]))


def _tag(member: type[BaseModel]) -> str:
    return typing.get_args(member.model_fields["type"].annotation)[0]


def _type(annotation, metadata=()) -> str:
    """Describe a type for people: 'number > 0', '[3 numbers]', 'one of 4, 8, 24', 'list of tables'."""
    text, bounds = _parts(annotation, list(metadata))
    return f"{text} {bounds}".strip()


def _parts(annotation, metadata: list) -> tuple[str, str]:
    """Return (what the type is, its bounds such as '> 0')."""
    origin, args = typing.get_origin(annotation), typing.get_args(annotation)
    if origin is typing.Annotated:
        return _parts(args[0], [*metadata, *annotation.__metadata__])
    flat = [inner for meta in metadata for inner in (meta.metadata if isinstance(meta, FieldInfo) else [meta])]
    bounds = ", ".join(f"{symbol} {getattr(meta, attr)}" for meta in flat for kind, attr, symbol in _BOUNDS
                       if isinstance(meta, kind))  # fmt: skip
    if origin is typing.Literal:
        return "one of " + ", ".join(repr(a) if isinstance(a, str) else str(a) for a in args), bounds
    if origin is tuple:
        items = {_parts(arg, []) for arg in args}
        if len(items) == 1:
            name, each = items.pop()
            return f"[{len(args)} {name}s" + (f", each {each}]" if each else "]"), bounds
        return "[" + ", ".join(map(_type, args)) + "]", bounds
    if origin is list:
        return ("list of tables" if _members_any(args[0]) else f"list of {_parts(args[0], [])[0]}s"), bounds
    if args and type(None) in args:
        inner = " or ".join(_type(arg) for arg in args if arg is not type(None))
        return f"{inner} {bounds}".strip() + ", optional", ""
    if args:
        return " or ".join(_type(arg) for arg in args), bounds
    if _is_section(annotation):
        return "table", bounds
    return _NAMES.get(annotation, getattr(annotation, "__name__", str(annotation))), bounds


def _members_any(annotation) -> bool:
    origin, args = typing.get_origin(annotation), typing.get_args(annotation)
    if origin is typing.Annotated:
        return _members_any(args[0])
    return _is_section(annotation) or any(_is_section(arg) for arg in args)


def _default(field: FieldInfo) -> str:
    if field.default is PydanticUndefined:
        return "required"
    if isinstance(field.default, BaseModel):
        return "table"
    value = list(field.default) if isinstance(field.default, tuple) else field.default
    return "none" if value is None else f"`{value!r}`"
