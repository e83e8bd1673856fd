"""The registry of network kinds: one canonical name per network, validation, bounds."""

import numpy as np
import pytest

from springflow import networks
from springflow.analysis.modes import largest_frequency

CONFIG = {"networks": {"ico": {"kind": "regular", "p": 1, "q": 0},
                       "also_ico": {"kind": "regular", "p": 1, "q": 0},
                       "am": {"kind": "amorphous", "n": 30, "seed": 2}}}


def test_aliases_and_spellings_resolve_to_one_canonical_name():
    names = ["ico", "also_ico", "regular_p1_q0", "regular_p01_q00"]
    assert networks.canonical_list(names, CONFIG) == ["regular_p1_q0"]
    assert networks.canonical("am", CONFIG) == "amorphous_n30_s2"
    assert networks.aliases(CONFIG) == {"ico": "regular_p1_q0", "also_ico": "regular_p1_q0",
                                        "am": "amorphous_n30_s2"}


def test_mirror_images_are_different_networks():
    a, b = networks.canonical("regular_p7_q3", {}), networks.canonical("regular_p3_q7", {})
    assert a != b
    assert networks.size(networks.resolve(a, {})) == networks.size(networks.resolve(b, {}))


@pytest.mark.parametrize("name,message", [
    ("regular_p0_q0", r"p = 0: must be an integer >= 1"),
    ("amorphous_n3_s1", r"n = 3: must be an integer >= 4"),
    ("regular_p\u0662_q0", "unknown network"),      # Arabic-Indic digit two
    ("regular_p2_q0\n", "unknown network"),
    ("cubic_p2", "unknown network"),
])
def test_bad_canonical_names_are_refused(name, message):
    with pytest.raises(networks.NetworkError, match=message):
        networks.resolve(name, {})


@pytest.mark.parametrize("spec,message", [
    ({"kind": "cubic", "p": 1}, "network kind must be one of"),
    ({"kind": "regular", "p": 1}, "needs 'q'"),
    ({"kind": "regular", "p": 1, "q": 0, "n": 4}, "not \\['n'\\]"),
    ({"kind": "regular", "p": True, "q": 0}, "must be an integer"),
])
def test_bad_specs_are_refused(spec, message):
    with pytest.raises(networks.NetworkError, match=message):
        networks.normalize(spec)


def test_labels_and_families():
    assert networks.label({"kind": "regular", "p": 7, "q": 0}) == "(7,0)"
    assert networks.label({"name": "x", "kind": "amorphous", "n": 1002, "seed": 1}) == \
        "amorphous, V = 1002"
    assert networks.family({"kind": "amorphous", "n": 10, "seed": 1}) == "amorphous"
    assert set(networks.FAMILIES) == {"regular", "amorphous"}
    with pytest.raises(networks.NetworkError):
        networks.family({"kind": "nope"})


def test_size_without_building_matches_the_build():
    for name in ("regular_p2_q1", "amorphous_n40_s1"):
        spec = networks.resolve(name, {})
        assert networks.build(spec).V == networks.size(spec)


def test_omega_max_bounds_hold_on_stress_free_networks():
    """The cheap bounds of the config check bracket omega_max (built regular networks are
    scaled to mean bond length l0, so springs at l0 = their own lengths are stress-free)."""
    for p, q in ((1, 0), (2, 1), (4, 0)):
        spec = {"kind": "regular", "p": p, "q": q}
        mesh = networks.build(spec)
        lengths = np.linalg.norm(mesh.positions[mesh.bonds[:, 1]]
                                 - mesh.positions[mesh.bonds[:, 0]], axis=1)
        omega = largest_frequency(mesh.positions, mesh.bonds, 1.0, lengths)
        lower, upper = networks.omega_max_bounds(spec, max_strain=0.0)
        assert lower <= omega <= upper, (p, q, lower, omega, upper)


def test_stressfree_kind_is_named_sized_and_built_only_from_its_search():
    spec = networks.resolve("stressfree_n200", {})
    assert spec == {"kind": "stressfree", "n": 200}
    assert networks.canonical_name(spec) == "stressfree_n200"
    assert networks.size(spec) == 200 and networks.family(spec) == "amorphous"
    assert networks.searched(spec) and not networks.searched({"kind": "amorphous", "n": 9,
                                                              "seed": 1})
    with pytest.raises(networks.NetworkError, match="seed search"):
        networks.build(spec)
    with pytest.raises(networks.NetworkError, match="seed"):
        networks.normalize({"kind": "stressfree", "n": 200, "seed": 3})


def test_schema_network_kinds_are_the_registry(root):
    """The schema's if/then block of each kind states exactly the registry's parameters,
    their minimums and nothing else; its kind enums (a network's, the force-free stop's
    scope) are the registry's kinds."""
    import yaml

    schema = yaml.safe_load((root / "workflow/schemas/config.schema.yaml").read_text())
    spec = schema["properties"]["networks"]["additionalProperties"]
    assert spec["properties"]["kind"]["enum"] == list(networks.KINDS)
    scope = schema["properties"]["relaxation"]["properties"]["force_free_kinds"]
    assert scope["items"]["enum"] == list(networks.KINDS)  # the force-free stop's scope
    blocks = {b["if"]["properties"]["kind"]["const"]: b["then"] for b in spec["allOf"]}
    assert set(blocks) == set(networks.KINDS)
    for kind, nk in networks.KINDS.items():
        then = blocks[kind]
        assert set(then["required"]) == set(nk.params), kind
        assert then["additionalProperties"] is False, kind
        props = {k: v for k, v in then["properties"].items() if k != "kind"}
        assert set(props) == set(nk.params), kind
        for p, minimum in nk.params.items():
            assert props[p]["type"] == "integer", (kind, p)
            assert props[p]["minimum"] == minimum, (kind, p)


def test_a_new_family_needs_no_plotting_edit(monkeypatch):
    """Line styles and their key come from the registry's families, so a family the
    figures have never seen gets the next style instead of a KeyError."""
    from springflow.plotting import family_linestyle, family_linestyle_key

    monkeypatch.setattr(networks, "FAMILIES", (*networks.FAMILIES, "crystalline"))
    assert family_linestyle("regular") == "-" and family_linestyle("amorphous") == "--"
    assert family_linestyle("crystalline") == ":"
    assert family_linestyle_key(["amorphous", "regular", "crystalline"]) == \
        "solid: regular, dashed: amorphous, dotted: crystalline"
