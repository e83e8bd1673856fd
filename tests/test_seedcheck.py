"""springflow.seedcheck on reports with a known answer."""

from springflow.seedcheck import compare


def _rep(verdicts):
    return {"claims": [{"id": k, "verdict": v, "measured_value": 1.0}
                       for k, v in verdicts.items()]}


def test_a_flipped_verdict_is_seed_sensitive_and_only_it():
    a = _rep({"x": "agrees", "y": "disagrees", "z": "agrees"})
    b = _rep({"x": "agrees", "y": "agrees", "z": "agrees", "new": "agrees"})
    out = compare(a, b)
    assert out["seed_sensitive"] == ["y"] and out["compared"] == 3
    assert [r["seed_sensitive"] for r in out["claims"]] == [False, True, False]
