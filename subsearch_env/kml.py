"""KML twins of the GeoJSON products (:mod:`.geo`), for Google Earth, written by fastkml.

:func:`write_kml` turns a FeatureCollection of :mod:`.geo` into a KML Document: a Placemark a
feature, named by its ``name`` (else its kind), its other scalar properties as ExtendedData,
styled by kind: the containment regions in reds from dark (50 %) to light (95 %), the
probability grid's cells shaded by their probability, the tracks a colour per policy.
"""

from __future__ import annotations

import warnings
from pathlib import Path
from typing import Any

from .atomic import write_text

__all__ = ["write_kml"]

# KML colours are aabbggrr
_CONTAINMENT = {0.5: "ff0d0067", 0.9: "ff1d18cb", 0.95: "ff2c3bef"}
_TRACKS = ("ffb4771f", "ff0e7fff", "ff2ca02c", "ff2827d6", "ffbd6794", "ff4b568c")
_GRID_CLASSES = 8  # the grid's cells shaded in this many steps of probability


def _fastkml():  # noqa: ANN202 - the fastkml module
    with warnings.catch_warnings():
        # without lxml fastkml writes unindented XML, which Google Earth reads alike
        warnings.filterwarnings("ignore", message="Package `lxml` missing")
        import fastkml
    try:  # KML's namespace as the default one, unprefixed, as Google Earth writes its files
        fastkml.config.etree.register_namespace("", fastkml.config.KMLNS.strip("{}"))
    except ValueError:  # an etree that takes no default prefix writes kml: prefixes, also KML
        pass
    return fastkml


def _style(fastkml: Any, style_id: str, line: str, fill: str | None = None) -> Any:
    styles = [fastkml.LineStyle(color=line, width=2.0)]
    if fill is not None:
        styles.append(fastkml.PolyStyle(color=fill))
    return fastkml.Style(id=style_id, styles=styles)


def write_kml(path: str | Path, collection: dict[str, Any]) -> Path:
    """Write the KML of a :mod:`.geo` FeatureCollection to ``path``, whole or not at all."""
    fastkml = _fastkml()
    from fastkml.data import Data, ExtendedData
    from pygeoif.factories import shape

    features = collection["features"]
    styles, placemarks = {}, []
    policies = list(dict.fromkeys(f["properties"].get("policy") for f in features))
    top = max((f["properties"].get("probability", 0.0) for f in features), default=0.0) or 1.0
    for feature in features:
        p = feature["properties"]
        kind = p.get("kind", "cell" if "probability" in p else "feature")
        if kind == "containment":
            share = p["share"]
            colour = _CONTAINMENT.get(share, "ff0000ff")
            style_id = f"containment-{share:g}"
            styles.setdefault(style_id, _style(fastkml, style_id, colour, "33" + colour[2:]))
        elif kind == "track":
            colour = _TRACKS[policies.index(p.get("policy")) % len(_TRACKS)]
            style_id = f"track-{policies.index(p.get('policy'))}"
            styles.setdefault(style_id, _style(fastkml, style_id, colour))
        elif kind == "cell":
            step = min(int(p["probability"] / top * _GRID_CLASSES), _GRID_CLASSES - 1)
            alpha = 0x20 + step * (0xC0 // (_GRID_CLASSES - 1))
            style_id = f"cell-{step}"
            styles.setdefault(style_id, _style(fastkml, style_id, "00000000", f"{alpha:02x}1d18cb"))
        else:
            style_id = None
        data = [
            Data(name=k, value=str(v))
            for k, v in p.items()
            if v is not None and isinstance(v, (str, int, float, bool))
        ]
        placemarks.append(
            fastkml.Placemark(
                name=str(p.get("name", kind)),
                style_url=None if style_id is None else fastkml.StyleUrl(url=f"#{style_id}"),
                extended_data=ExtendedData(elements=data) if data else None,
                geometry=shape(feature["geometry"]),
            )
        )
    document = fastkml.Document(
        name=str(collection.get("name", "subsearch")),
        styles=list(styles.values()),
        features=placemarks,
    )
    path = Path(path)
    write_text(path, fastkml.KML(features=[document]).to_string(precision=7) + "\n")
    return path
