import numpy as np
import pytest

from springflow.mesh import (
    coordination,
    graph_distances,
    regular,
    topology,
    triangulation_number,
    validate_closed_manifold,
)

PQ = [(1, 0), (1, 1), (2, 0), (2, 1), (1, 2), (3, 0), (3, 1), (1, 3), (2, 2), (3, 2),
      (4, 1), (5, 0), (4, 3), (3, 4), (5, 2), (7, 0), (7, 3), (6, 1)]


@pytest.mark.parametrize("p,q", PQ)
def test_caspar_klug_topology(p, q):
    m = regular(p, q)
    T = p * p + p * q + q * q
    assert triangulation_number(p, q) == T
    assert (m.V, m.E, m.F) == (10 * T + 2, 30 * T, 20 * T)
    topo = topology(m)  # validates the closed, oriented manifold
    assert topo.euler == 2
    assert topo.floppy_3d == 0
    assert topo.floppy_sphere == -m.V
    assert topo.total_charge_over_pi3 == 12
    z = coordination(m.bonds, m.V)
    assert np.count_nonzero(z == 5) == 12
    assert np.all((z == 5) | (z == 6))


@pytest.mark.parametrize("p,q", PQ)
def test_five_fold_neighbours_are_p_plus_q_apart(p, q):
    m = regular(p, q)
    fives = np.flatnonzero(coordination(m.bonds, m.V) == 5)
    d = graph_distances(m.bonds, m.V, fives)[:, fives]
    np.fill_diagonal(d, np.inf)
    nearest = d.min(axis=1)
    assert np.all(nearest == p + q)
    # each disclination has five nearest disclinations (the icosahedron's vertex figure)
    assert np.all(np.sum(d == p + q, axis=1) == 5)


@pytest.mark.parametrize("p,q", [(1, 0), (2, 1), (7, 3)])
def test_geometry_scaled_oriented_on_sphere(p, q):
    m = regular(p, q, l0=1.0)
    assert np.mean(m.bond_lengths()) == pytest.approx(1.0, rel=1e-12)
    r = np.linalg.norm(m.positions, axis=1)
    assert np.ptp(r) < 1e-12 * r.mean()
    # outward orientation: positive signed volume
    x = m.positions[m.triangles]
    vol = np.einsum("ij,ij->i", x[:, 0], np.cross(x[:, 1], x[:, 2])).sum() / 6
    assert vol > 0
    assert np.all(np.diff(m.bonds, axis=1) > 0)
    assert np.array_equal(m.bonds, np.unique(m.bonds, axis=0))


def _walk_hits_disclination(m, p, q, turn):
    """From a five-fold vertex, go p bonds straight, turn 60 degrees (+1 left, -1 right,
    seen from outside) and go q bonds straight: does some start reach another five-fold?

    Purely topological (uses the outward face orientation), so it tells handedness.
    """
    nxt = {}
    for a, b, c in m.triangles.tolist():
        nxt[(a, b)], nxt[(b, c)], nxt[(c, a)] = c, a, b  # CCW successor around the first

    def ring(v, start):
        out = [start]
        while (w := nxt[(v, out[-1])]) != start:
            out.append(w)
        return out

    z = coordination(m.bonds, m.V)
    for v0 in np.flatnonzero(z == 5):
        start = next(b for (a, b) in nxt if a == v0)
        for first in ring(int(v0), start):
            prev, cur, ok = int(v0), first, True
            for step in range(1, p + q):
                r = ring(cur, prev)
                if len(r) != 6:
                    ok = False
                    break
                prev, cur = cur, r[3 + turn] if step == p else r[3]
            if ok and z[cur] == 5 and cur != v0:
                return True
    return False


@pytest.mark.parametrize("p,q", [(2, 1), (3, 1), (4, 3), (5, 2)])
def test_chiral_pairs_are_mirror_images(p, q):
    a, b = regular(p, q), regular(q, p)
    # congruent up to a reflection: identical distance spectra
    da = np.sort(np.linalg.norm(a.positions[:, None] - a.positions[None], axis=-1).ravel())
    db = np.sort(np.linalg.norm(b.positions[:, None] - b.positions[None], axis=-1).ravel())
    np.testing.assert_allclose(da, db, atol=1e-9)
    # but of opposite handedness: the (p, q) walk between disclinations turns one way
    # on (p, q) and the other way on (q, p), never both
    left_a, right_a = (_walk_hits_disclination(a, p, q, t) for t in (+1, -1))
    left_b, right_b = (_walk_hits_disclination(b, p, q, t) for t in (+1, -1))
    assert left_a != right_a
    assert (left_a, right_a) == (right_b, left_b)


@pytest.mark.parametrize("p", [2, 3, 5])
def test_achiral_walk_turns_both_ways(p):
    m = regular(p, 0)
    assert _walk_hits_disclination(m, p, 0, +1) and _walk_hits_disclination(m, p, 0, -1)
    mp = regular(p, p)
    assert _walk_hits_disclination(mp, p, p, +1) and _walk_hits_disclination(mp, p, p, -1)


@pytest.mark.parametrize("bad", [(0, 0), (-1, 2), (2, -1), (1.5, 0), ("3", 0), (True, 0)])
def test_bad_pq_rejected(bad):
    with pytest.raises(ValueError, match=r"p|q"):
        regular(*bad)


def test_bad_l0_rejected():
    with pytest.raises(ValueError, match="l0"):
        regular(2, 0, l0=-1.0)


def test_manifold_validation_detects_defects():
    m = regular(2, 0)
    validate_closed_manifold(m.triangles, m.V)
    with pytest.raises(ValueError, match="only one face|not closed"):
        validate_closed_manifold(m.triangles[1:], m.V)
    flipped = m.triangles.copy()
    flipped[0] = flipped[0, [0, 2, 1]]
    with pytest.raises(ValueError, match="inconsistently oriented|occurs"):
        validate_closed_manifold(flipped, m.V)
    degenerate = m.triangles.copy()
    degenerate[0, 1] = degenerate[0, 0]
    with pytest.raises(ValueError, match="degenerate"):
        validate_closed_manifold(degenerate, m.V)
    with pytest.raises(ValueError, match="belong to no face"):
        validate_closed_manifold(m.triangles, m.V + 1)


def test_mesh_is_immutable():
    m = regular(1, 0)
    with pytest.raises(ValueError):
        m.positions[0, 0] = 1.0
    with pytest.raises(AttributeError):
        m.positions = np.zeros((12, 3))


def test_flat_faced_start_is_a_zero_energy_polyhedron_for_q_zero():
    """The same points on the icosahedron's flat faces: for (7,0) every spring is at rest
    length and the out-of-plane deviation vanishes; for a chiral (2,1) springs cross the
    folds and differ. Same topology as the spherical network."""
    import numpy as np

    from springflow import networks
    from springflow.analysis.shape import bond_strain, out_of_plane
    from springflow.mesh import coordination, regular

    flat = networks.build({"kind": "flatfaced", "p": 7, "q": 0})
    sph = regular(7, 0)
    assert flat.V == sph.V == 492 and np.array_equal(flat.bonds, sph.bonds)
    assert np.abs(bond_strain(flat.positions, flat.bonds)).max() < 1e-12
    z = coordination(flat.bonds, flat.V)
    x = flat.positions - flat.positions.mean(axis=0)
    assert out_of_plane(x, np.flatnonzero(z == 5)).max < 1e-12
    chiral = networks.build({"kind": "flatfaced", "p": 2, "q": 1})
    assert np.abs(bond_strain(chiral.positions, chiral.bonds)).max() > 1e-3
    assert networks.canonical_name({"kind": "flatfaced", "p": 7, "q": 0}) == "flatfaced_p7_q0"
    assert networks.label({"kind": "flatfaced", "p": 7, "q": 0}) == "(7,0) flat-faced"


def test_blended_starts_lie_between_the_flat_faces_and_the_sphere():
    """blend = 0 is the flat-faced network, blend = 1 the spherical one (up to the common
    scaling to mean bond l0); in between every point lies on its own ray, its radius
    between the two; the topology is the same."""
    import numpy as np

    from springflow.mesh.regular import regular

    flat, sphere = regular(4, 1, flat=True), regular(4, 1)
    b0, b1, half = regular(4, 1, blend=0.0), regular(4, 1, blend=1.0), regular(4, 1, blend=0.5)
    np.testing.assert_allclose(b0.positions, flat.positions, atol=1e-12)
    np.testing.assert_allclose(b1.positions, sphere.positions, atol=1e-12)
    for m in (b0, b1, half):
        np.testing.assert_array_equal(m.bonds, sphere.bonds)
    u = lambda x: x / np.linalg.norm(x, axis=1, keepdims=True)  # noqa: E731
    np.testing.assert_allclose(u(half.positions), u(sphere.positions), atol=1e-12)
    r = [np.linalg.norm(m.positions, axis=1) / np.linalg.norm(m.positions, axis=1).max()
         for m in (b0, half, b1)]
    assert np.all(r[1] >= np.minimum(r[0], r[2]) - 1e-12)
    assert np.all(r[1] <= np.maximum(r[0], r[2]) + 1e-12)
    with pytest.raises(ValueError, match="blend"):
        regular(4, 1, blend=1.5)
