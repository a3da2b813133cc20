"""Load scene files and built-in scenes, apply ``--set`` overrides, validate, and write them back."""

import difflib
import re
import tomllib
import typing
from importlib import resources
from pathlib import Path
from typing import Any

import tomli_w
from pydantic import BaseModel, ValidationError

from clothsim.core.errors import SceneError
from clothsim.io.schema import Scene

DEFAULT_SCENE = "sphere"
_UNIT = re.compile(r"(\[[^\]]+\])\s*$")


def builtin_scenes() -> dict[str, str]:
    """Return ``{name: description}`` of the scenes shipped inside the package."""
    folder = resources.files("clothsim") / "scenes"
    found = {}
    for entry in sorted(folder.iterdir(), key=lambda e: e.name):
        if entry.name.endswith(".toml"):
            found[entry.name.removesuffix(".toml")] = tomllib.loads(entry.read_text()).get("description", "")
    return found


def load_scene(source: str | Path | None = None, overrides: list[str] = ()) -> Scene:
    """Read a scene from a file path or a built-in name (default: ``sphere``) and validate it.

    Args:
        source: A path to a TOML file, or the name of a built-in scene.
        overrides: ``key.path=value`` strings; the value is read as TOML, else taken as a string.

    Raises:
        SceneError: The file is missing or malformed, an override is malformed, or a key is wrong.
    """
    label, text, default_name, folder = _read_source(DEFAULT_SCENE if source is None else source)
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        raise SceneError(f"{label}: TOML syntax error: {error}") from None
    data.setdefault("name", default_name)
    for override in overrides:
        _apply_override(data, override)
    _resolve_paths(data, folder)
    return validate_scene(data, label=label)


def _resolve_paths(data: dict[str, Any], folder: Path) -> None:
    """Make relative mesh paths relative to the scene file's folder, so a scene runs from anywhere."""
    colliders = data.get("colliders")
    for collider in colliders if isinstance(colliders, list) else ():
        for key in ("path", "animation"):
            if isinstance(collider, dict) and isinstance(collider.get(key), str):
                collider[key] = str((folder / Path(collider[key]).expanduser()).resolve())
    cloth = data.get("cloth")
    if isinstance(cloth, dict) and isinstance(cloth.get("mesh"), str):
        cloth["mesh"] = str((folder / Path(cloth["mesh"]).expanduser()).resolve())


def validate_scene(data: dict[str, Any], *, label: str = "scene") -> Scene:
    """Validate a scene dictionary; the first problem becomes a one-line SceneError."""
    try:
        return Scene.model_validate(data)
    except ValidationError as error:
        # an unknown key first: a misspelt key also explains the "missing" one it was meant to be
        problems = sorted(error.errors(), key=lambda problem: problem["type"] != "extra_forbidden")
        more = f" (and {len(problems) - 1} more)" if len(problems) > 1 else ""
        raise SceneError(f"{label}: {_describe(problems[0])}{more}") from None


def scene_to_toml(scene: Scene) -> str:
    """Return the fully resolved scene, every default filled in, as TOML text."""
    return tomli_w.dumps(scene.model_dump(mode="json", exclude_none=True))


def _read_source(source: str | Path) -> tuple[str, str, str, Path]:
    """Return (label for messages, TOML text, default scene name, folder that relative paths start from)."""
    path = Path(source)
    if path.is_file():
        try:
            return str(path), path.read_text(encoding="utf-8"), path.stem, path.resolve().parent
        except (OSError, UnicodeDecodeError) as error:
            raise SceneError(f"{path}: cannot read scene file: {error}") from None
    builtin = resources.files("clothsim") / "scenes" / f"{source}.toml"
    if "/" not in str(source) and builtin.is_file():
        folder = Path(str(resources.files("clothsim") / "scenes"))
        return f"built-in scene {source!r}", builtin.read_text(encoding="utf-8"), str(source), folder
    names = ", ".join(builtin_scenes())
    raise SceneError(f"{source}: no such scene file or built-in scene (built-ins: {names})")


def _apply_override(data: dict[str, Any], override: str) -> None:
    """Set ``a.b[2].c=value`` (or ``a.b.2.c=value``) in the nested scene dictionary."""
    key, sep, raw = override.partition("=")
    key = key.strip()
    if not sep or not key:
        raise SceneError(f"--set {override!r}: expected key=value, e.g. solver.substeps=20")
    try:
        value = tomllib.loads(f"value = {raw.strip()}")["value"]
    except tomllib.TOMLDecodeError:
        value = raw.strip()
    parts: list[str | int] = [int(p) if p.isdigit() else p for p in re.split(r"\.|\[|\]\.?", key) if p]
    node: Any = data
    for depth, part in enumerate(parts):
        where = _format_loc(parts[: depth + 1])
        last = depth == len(parts) - 1
        if isinstance(part, int):
            if not isinstance(node, list) or part >= len(node):
                size = len(node) if isinstance(node, list) else 0
                raise SceneError(
                    f"--set {key}: {where} does not exist ({_format_loc(parts[:depth])} has {size} entries)"
                )
        elif not isinstance(node, dict):
            raise SceneError(f"--set {key}: {_format_loc(parts[:depth])} is not a table")
        if last:
            node[part] = value
        else:
            if isinstance(part, str) and part not in node:
                node[part] = {}
            node = node[part]


def _format_loc(loc: list[str | int] | tuple) -> str:
    text = ""
    for part in loc:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text


def _describe(problem: dict[str, Any]) -> str:
    """Turn one pydantic error into ``path: value message [unit]``."""
    loc, parent, field = _walk(problem["loc"])
    path = _format_loc(loc) or "scene"
    kind = problem["type"]
    if kind == "extra_forbidden":
        known = list(parent.model_fields) if parent else []
        close = difflib.get_close_matches(str(loc[-1]), known, n=1)
        hint = f"; did you mean {close[0]!r}?" if close else f"; valid keys: {', '.join(known)}"
        return f"{path}: unknown key{hint}"
    if kind == "missing" and isinstance(loc[-1], int) and field is not None:
        return f"{_format_loc(loc[:-1])}: needs {_length(field.annotation)} values"
    if kind == "missing":
        return f"{path}: required key is missing"
    unit = _UNIT.search(field.description or "") if field else None
    if isinstance(problem["input"], dict):  # a table's own rule (keys that go together): the table is no value
        return f"{path}: {_expected(problem)}"
    value = list(problem["input"]) if isinstance(problem["input"], tuple) else problem["input"]  # as written
    return f"{path}: {value!r} {_expected(problem)}" + (f" {unit.group(1)}" if unit else "")


_EXPECTED = {
    "greater_than": "must be > {gt}",
    "greater_than_equal": "must be >= {ge}",
    "less_than": "must be < {lt}",
    "less_than_equal": "must be <= {le}",
    "finite_number": "must be a finite number",
    "float_type": "must be a number",
    "int_type": "must be an integer",
    "string_type": "must be a string",
    "bool_type": "must be true or false",
    "list_type": "must be a list",
    "tuple_type": "must be a list",
    "too_short": "must have {min_length} items",
    "too_long": "must have {max_length} items",
    "model_type": "must be a table",
    "model_attributes_type": "must be a table",
}


def _expected(problem: dict[str, Any]) -> str:
    """Say what a key must be, e.g. 'must be > 0', in the words of the scene file."""
    template = _EXPECTED.get(problem["type"])
    if template is not None:
        try:
            context = {
                key: f"{value:g}" if isinstance(value, float) else value
                for key, value in problem.get("ctx", {}).items()
            }
            return template.format(**context)
        except KeyError:
            pass
    message = problem["msg"].removeprefix("Value error, ")
    return message[0].lower() + message[1:]


def _length(annotation: Any) -> int:
    """The number of items of a fixed-length (possibly annotated) tuple type."""
    while typing.get_origin(annotation) is typing.Annotated:
        annotation = typing.get_args(annotation)[0]
    return len(typing.get_args(annotation))


def _walk(loc: tuple) -> tuple[list[str | int], type[BaseModel] | None, Any]:
    """Follow an error location through the schema.

    Returns the location without the union tags pydantic inserts, the model that holds the last key,
    and that key's field (None where the key is unknown).
    """
    candidates: list[type[BaseModel]] = [Scene]
    parent: type[BaseModel] | None = None
    field = None
    clean: list[str | int] = []
    for part in loc:
        if isinstance(part, int):
            clean.append(part)
            continue
        tagged = [m for m in candidates if part in _tags(m)]
        if len(candidates) > 1 and tagged:
            candidates = tagged
            continue
        clean.append(part)
        owner = next((m for m in candidates if part in m.model_fields), None)
        parent = candidates[0] if owner is None else owner
        field = owner.model_fields[part] if owner else None
        candidates = _models_in(field.annotation) if field else []
    return clean, parent, field


def _models_in(annotation: Any) -> list[type[BaseModel]]:
    """Return the scene sections an annotation holds: the class itself, or list items, or union members."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return [annotation]
    return [model for arg in getattr(annotation, "__args__", ()) for model in _models_in(arg)]


def _tags(model: type[BaseModel]) -> tuple:
    """Return the values of a union member's ``type`` tag."""
    tag = model.model_fields.get("type")
    return getattr(tag.annotation, "__args__", ()) if tag else ()
