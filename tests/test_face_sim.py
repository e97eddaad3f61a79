"""face_sim: stability over random activations, muscle directions, renderer output and detection."""
import os

import numpy as np
import pytest

os.environ.setdefault('NUMBA_NUM_THREADS', '1')

from face_sim.muscles import ACTUATOR_NAMES, MUSCLE_NAMES, N_MUSCLES, activation_from_dict, neutral_activation


@pytest.fixture(scope='module')
def model():
    from face_sim.tissue import FaceModel
    return FaceModel()


def test_actuator_names():
    assert len(MUSCLE_NAMES) == 52 and len(set(MUSCLE_NAMES)) == 52
    assert ACTUATOR_NAMES[-3:] == ['jaw_rotation', 'jaw_slide', 'jaw_twist']
    with pytest.raises(ValueError, match='unknown'):
        activation_from_dict({'nonexistent_muscle': 1.0})


def test_mesh_opened_and_subdivided(model):
    from face_sim.mesh import hole_triangles, load_canonical_mesh
    v, uv, t = load_canonical_mesh()
    assert v.shape == (468, 3) and t.shape == (898, 3) and hole_triangles(t).sum() == 46
    assert model.n_surface == 1790 and model.n_free == 3 * 1790


def _check(model):
    x = model.x
    assert np.all(np.isfinite(x))
    # bounded displacement relative to where the skull (jaw included) carries the rest shape, in cm; the lip
    # corners under the (strong) depressors with the jaw open, slid and twisted reach ~3.2 cm in 2-iteration
    # transients after random activation jumps (it was 2.5 cm before the muscles were strengthened)
    assert np.abs(x - model.carried_rest()).max() < 3.5


def _random_activation(rng):
    """Each actuator on with probability .3, at a level from U[0, 1] (as benchmarks/face_stability.py)."""
    n = len(ACTUATOR_NAMES)
    return rng.uniform(0, 1, n) * (rng.uniform(size=n) < 0.3)


def _note_folds(model, folded, key):
    count = model.inverted_elements()
    if count:
        folded[key] = count


def test_random_activations_stable(model):
    """2,000 random vectors in video mode (each actuator on with p = .3 at a level from U[0, 1], a new
    vector every frame), 30 random stills, all zeros, all ones and each actuator alone: finite, bounded
    displacement, and no inverted element in any of them (docs/face.md, "Folds, session 7")."""
    rng = np.random.default_rng(0)
    model.reset()
    folded = {}
    for k in range(2000):     # video mode: a new random vector every frame
        a = _random_activation(rng)
        model.step(a, iterations=2)
        _note_folds(model, folded, k)
        if k % 50 == 0:
            _check(model)
    for k in range(30):         # random stills, each settled from rest
        a = _random_activation(rng)
        model.reset()
        model.settle(a)
        _check(model)
        _note_folds(model, folded, f'still {k}')
    for name, a in (('all zero', np.zeros(len(ACTUATOR_NAMES))), ('all one', np.ones(len(ACTUATOR_NAMES)))):
        model.settle(a)
        _check(model)
        _note_folds(model, folded, name)
    for j, name in enumerate(ACTUATOR_NAMES):
        a = neutral_activation()
        a[j] = 1.0
        model.reset()
        model.step(a, iterations=30)
        _check(model)
        _note_folds(model, folded, name)
    assert not folded, f'inverted elements (frame or vector: count): {folded}'


def test_no_inverted_elements(model):
    """Neutral, the jaw fully open and every muscle pair alone at full activation settle without an inverted
    triangle or inside-out prism (the anti-inversion projection in face_sim.tissue)."""
    from face_sim.muscles import pair_names
    vectors = [neutral_activation(), activation_from_dict({'jaw_rotation': 1.0})]
    vectors += [activation_from_dict({pair: 1.0}) for pair in pair_names()]
    for a in vectors:
        model.reset()
        model.settle(a, max_iterations=100)
        assert model.inverted_elements() == 0


def test_the_rest_face_shortens_the_chin_and_leaves_the_face_above_the_lower_lip():
    """config rest_face.chin_lift_cm: the chin's lowest point (landmark 152) rises by it, every node below the
    lower lip (17) by its share of the depth under the lip, and nothing above the lip moves."""
    from face_sim.mesh import load_canonical_mesh
    from face_sim.rest_face import relax
    from face_sim.tissue import load_tissue_config
    cfg = load_tissue_config()['rest_face']
    lift = float(cfg['chin_lift_cm'])
    assert lift > 0
    canonical = load_canonical_mesh()[0]
    flat, lifted = relax(canonical, {**cfg, 'chin_lift_cm': 0.0}), relax(canonical, cfg)
    rise = lifted[:, 1] - flat[:, 1]
    assert rise[152] == pytest.approx(lift)
    above = canonical[:, 1] >= canonical[17, 1]
    assert np.array_equal(lifted[above], flat[above])
    below = np.flatnonzero(~above)
    order = below[np.argsort(-canonical[below, 1])]                  # from the lip down to the chin
    assert np.all(np.diff(rise[order]) >= -1e-12) and np.all(rise[below] > 0)
    assert np.array_equal(lifted[:, [0, 2]], flat[:, [0, 2]])        # only heights change


def test_lips_meet_at_rest_and_do_not_pass_through_each_other(model):
    """The rest face's lips are closed (config rest_face); pressed together by the mentalis and the orbicularis
    oris (without contact the lower lip rose .25 / .49 / .58 cm past the upper), the state (held by the
    constrained solver's stiff pair terms) lets them at most .3 mm past each other and the surface shown keeps
    the contact gap (within .1 mm)."""
    model.reset()
    model.settle(neutral_activation())
    assert 0.0 <= model.skin[13, 1] - model.skin[14, 1] < 0.1, 'lips parted at rest'
    upper, lower = model.lip_pairs.T
    for pressed in ({'mentalis': 1.0}, {'orbicularis_oris_peripheralis': 1.0},
                    {'mentalis': 1.0, 'orbicularis_oris_peripheralis': 1.0}):
        model.reset()
        model.settle(activation_from_dict(pressed))
        assert np.min(model.x[upper, 1] - model.x[lower, 1]) > -0.03, pressed
        assert np.min(model.skin[upper, 1] - model.skin[lower, 1]) > model.lip_contact_gap - 0.01, pressed
        assert model.inverted_elements() == 0, pressed


def test_no_inverted_elements_all_one(model):
    model.reset()
    model.settle(np.ones(len(ACTUATOR_NAMES)))
    assert model.inverted_elements() == 0


def test_settle_stops_at_its_tolerance_and_says_how_long_it_ran(model):
    from face_sim.muscles import neutral_activation
    from face_sim.expressions import expression_activation
    model.reset()
    model.settle(neutral_activation(), max_iterations=2000, tolerance=1e-4)
    first = model.settle_iterations_used
    assert 20 <= first < 2000 and first % 20 == 0          # converged before the cap
    model.settle(neutral_activation(), max_iterations=2000, tolerance=1e-4)
    assert model.settle_iterations_used == 20               # already at equilibrium: one round
    model.reset()
    model.settle(expression_activation('joy', 1.0), max_iterations=40, tolerance=1e-12)
    assert model.settle_iterations_used == 40               # an unreachable tolerance runs to the cap
    model.reset()


def test_constrained_settle_converges_where_the_projected_one_cycles(model):
    """The shipped settle (solver.settle_solver constrained: the skull, eyeball and lid-line constraints as
    terms of the global step).  A random draw (face_stability.py's, seed 1, draw 0) on which the projected
    settle cycles for ever (a round moves .1 mm or more at 2,000 iterations) settles to a .1 mm round, with
    no inverted element, and its nodes sink no deeper below their skull planes than the projected settle's
    do (neither holds them at the mouth corners, where the lip contact and the anti-inversion pass move
    nodes after the projection)."""
    import copy
    from face_sim.tissue import FaceModel, load_tissue_config
    config = copy.deepcopy(load_tissue_config())
    assert config['solver']['settle_solver'] == 'constrained'
    config['solver']['settle_solver'] = 'projected'
    projected = FaceModel(tissue_config=config)
    rng = np.random.default_rng(1)
    activation = rng.uniform(0, 1, len(ACTUATOR_NAMES)) * (rng.uniform(size=len(ACTUATOR_NAMES)) < 0.3)
    model.reset()
    model.settle(activation, max_iterations=2000, tolerance=0.01)
    assert model.settle_iterations_used < 1000
    assert model.inverted_elements() == 0
    projected.settle(activation, max_iterations=2000, tolerance=0.01)
    assert projected.settle_iterations_used == 2000

    def deepest(m):
        n = m.n_surface
        return min(np.einsum('ij,ij->i', m.x[k * n:(k + 1) * n] - m.skull, m.constraint_normal_now)[m.has_skull].min()
                   for k in range(3))
    assert deepest(model) >= deepest(projected)
    model.reset()
    config['solver']['settle_solver'] = 'exact'
    with pytest.raises(ValueError, match='solver.settle_solver'):
        FaceModel(tissue_config=config)


def assert_stability_draws_settle(model, indices):
    """face_stability.py's random stills (seed 1) at `indices` settle to a .1 mm round well inside its cap."""
    rng = np.random.default_rng(1)
    size = len(ACTUATOR_NAMES)
    draws = [rng.uniform(0, 1, size) * (rng.uniform(size=size) < 0.3) for _ in range(max(indices) + 1)]
    for k in indices:
        model.reset()
        model.settle(draws[k], max_iterations=2000, tolerance=0.01)
        assert model.settle_iterations_used < 1000, k
        assert model.inverted_elements() == 0, k
    model.reset()


def test_lips_pressed_at_a_mouth_corner_settle(model):
    """Draws 26 and 29 of face_stability.py (seed 1) press the lips together near a mouth corner.  With the
    lip contact as a projection after each solve the corner node (inner-lip landmark 78 / 308) moved 1-2 mm a
    round at 2,000 and at 6,000 iterations; as pair terms of the constrained solve (solver.constrained
    lip_contact_weight) both settle to a .1 mm round (280 and 680 iterations)."""
    assert_stability_draws_settle(model, (26, 29))


def test_settles_under_the_nose_do_not_cycle(model):
    """Draws 57 and 91 of face_stability.py (seed 1) cycled for ever at fascia nodes under the nose (period
    about 300 iterations, 1.5 mm): the explicit volume force overshot where the fascia's springs are soft.  With
    the proximal term of the constrained solve (solver.constrained.proximal_weight) both settle to a .1 mm round."""
    assert_stability_draws_settle(model, (57, 91))


def test_a_settle_the_explicit_volume_force_kept_cycling_converges(model):
    """The full benchmark's still 78 (draw 1,578 of seed 1, after its 1,500 video frames) cycled for ever under
    the nose with the explicit volume force, proximal term and all; with volume preservation as a term of the
    global step (solver.constrained.implicit_volume) it settles to a .1 mm round (800 iterations)."""
    assert_stability_draws_settle(model, (1578,))


def test_the_implicit_volume_term_pushes_as_the_explicit_force(model):
    """At any state the implicit volume term's right side minus its matrix times the state is the explicit
    volume force (tissue_forces.volume_rhs), so the two have the same equilibria."""
    from face_sim.constraints import ConstraintTerms
    from face_sim.tissue_forces import volume_projection_rhs, volume_rhs
    implicit = ConstraintTerms(model, 5.0, 50.0, 3.0, True)
    volume_matrix = implicit.pair_matrix - ConstraintTerms(model, 5.0, 50.0, 3.0, False).pair_matrix
    x = model.rest + np.random.default_rng(0).normal(0.0, 0.05, model.rest.shape)
    n = model.n_surface
    pushed = np.zeros_like(x)
    volume_projection_rhs(x, model.prisms, model.rest_volume, model.volume_scale, implicit.volume_rest_norm,
                          implicit.volume_weight, n, pushed)
    pushed -= volume_matrix @ x
    explicit = np.zeros_like(x)
    volume_rhs(x, model.prisms, model.rest_volume, model.volume_scale, model.volume_stiffness, n, explicit)
    assert np.abs(explicit).max() > 0.01
    np.testing.assert_allclose(pushed, explicit, atol=1e-9)


def test_video_frames_hold_still_and_let_go(model):
    """At a constant activation in video mode the surface shown holds still, even where the shown pass
    reshapes a compressed region (the nostrils under the alar levator: 3 mm jumps from frame to frame
    when the pass started from the bare state each frame); back at neutral its correction fades, so the
    face comes back to the pass of its own state (docs/face.md, "Video-mode jitter, session 8")."""
    model.reset()
    llsan = activation_from_dict({'levator_labii_superioris_alaeque_nasi': 1.0})
    seen = []
    for frame in range(130):
        model.step(llsan)
        if frame >= 100:
            seen.append(model.landmarks().copy())
    moves = np.linalg.norm(np.diff(seen, axis=0), axis=2).max(axis=1)
    assert np.median(moves) < 0.05, np.median(moves)
    for _ in range(60):
        model.step(neutral_activation())
    own = model.x.copy()
    model._project_inversions(own, shown=True)
    assert np.abs(model.skin - own[:model.n_surface]).max() < 0.02


def test_inversion_count_follows_the_jaw(model):
    """All layers moved with the fully open jaw as its skull nodes are count no inversion (the un-carried
    rest normals would count the lower lip); one triangle folded over its edge counts one.  (With slide
    and twist as well, the linear blend in the jaw's band is itself not rigid and flips a band triangle.)"""
    model.reset()
    model.settle(np.r_[np.zeros(N_MUSCLES), 1.0, 0.5, 0.5], max_iterations=1)     # sets the jaw pose
    R, t = model.jaw_pose
    n = model.n_surface
    w = np.tile(model.jaw_weight, 3)[:, None]
    saved = model.shown.copy()
    try:
        model.shown[:] = (1 - w) * model.rest + w * (model.rest @ R.T + t)
        assert model.inverted_elements() == 0
        a, b, c = next(tri for tri in model.triangles if np.all(model.jaw_weight[tri] == 1.0))
        x = model.shown
        u = (x[b] - x[a]) / np.linalg.norm(x[b] - x[a])
        foot = x[a] + np.dot(x[c] - x[a], u) * u
        x[c] = 2.0 * foot - x[c]                    # c mirrored across edge ab, in the triangle's plane
        assert model.inverted_elements() >= 1
    finally:
        model.shown[:] = saved


def _displacement(model, values, landmark):
    model.reset()
    model.settle(activation_from_dict(values))
    return model.skin[landmark] - model.rest_skin[landmark]


def test_muscles_move_skin_the_right_way(model):
    d = _displacement(model, {'zygomaticus_major_R': 1.0}, 61)      # right mouth corner (x < 0)
    assert d[1] > 0.2 and d[0] < -0.1                               # up and out
    d = _displacement(model, {'frontalis_medialis': 1.0}, 107)      # inner brow
    assert d[1] > 0.15
    d = _displacement(model, {'depressor_anguli_oris': 1.0}, 61)
    assert d[1] < -0.2
    d = _displacement(model, {'jaw_rotation': 1.0}, 14)             # lower lip drops: mouth opens
    assert d[1] < -1.5
    d = _displacement(model, {'orbicularis_oculi_orbitalis': 1.0}, 145)
    assert d[1] > 0.1


def test_render_and_detect(model):
    from face_sim.renderer import FaceRenderer
    model.reset()
    model.settle(neutral_activation())
    image = FaceRenderer(256, 256, model=model).render()
    assert image.shape == (256, 256, 3) and image.dtype == np.uint8 and image.std() > 10
    import mediapipe as mp
    from mediapipe.tasks.python import BaseOptions, vision
    from neuroface.assets import face_landmarker_model
    options = vision.FaceLandmarkerOptions(base_options=BaseOptions(model_asset_path=str(face_landmarker_model())))
    with vision.FaceLandmarker.create_from_options(options) as detector:
        result = detector.detect(mp.Image(image_format=mp.ImageFormat.SRGB, data=image))
    assert len(result.face_landmarks) == 1
    with pytest.raises(ValueError, match='vertices'):
        FaceRenderer(256, 256, model=model).render(np.zeros((5, 3)))


def test_eyes_show_iris_and_pupil(model):
    """The eyeballs are painted sclera / iris / pupil (a white eyeball reads wider and cannot be tracked)."""
    from face_perception.extractor import AUExtractor
    from face_sim.renderer import FaceRenderer
    model.reset()
    model.settle(neutral_activation())
    image = FaceRenderer(256, 256, model=model).render()
    with AUExtractor(running_mode='image') as extractor:
        result = extractor.extract(image)
    assert result.success
    for iris_centre, eye_corners in ((468, (33, 133)), (473, (263, 362))):
        x, y = np.round(result.landmarks[iris_centre]).astype(int)
        iris = image[y - 1:y + 2, x - 1:x + 2].reshape(-1, 3).mean(axis=0)
        # sclera: the brightest pixel of the middle of the way from the inner corner to the iris (the lid
        # margin's dark line runs along the corner, so no one fixed point of that way is sure to be eyeball)
        corner, centre = np.array(result.landmarks[eye_corners[1]]), np.array(result.landmarks[iris_centre])
        line = [np.round(corner + t * (centre - corner)).astype(int) for t in np.linspace(0.3, 0.7, 9)]
        sclera = max(image[y, x].mean() for x, y in line)
        assert iris.max() < 120, iris
        assert iris.mean() < sclera - 60, (iris.mean(), sclera)


def test_skin_stays_out_of_the_eyeball(model):
    """The orbital orbicularis narrows the eye without pushing the skin around it into the rendered eyeball:
    no node near an eye ends up inside the eyeball by more than 0.06 cm beyond where it was at rest."""
    rest = [np.linalg.norm(model.rest_skin - c, axis=1) for c in model.eye_centres]
    for values in ({'orbicularis_oculi_orbitalis': 1.0}, {'orbicularis_oculi_orbitalis': 1.0, 'zygomaticus_major': 1.0},
                   {'corrugator_supercilii': 1.0, 'depressor_supercilii': 1.0, 'procerus': 1.0}):
        model.reset()
        model.settle(activation_from_dict(values))
        for e, centre in enumerate(model.eye_centres):
            depth = np.minimum(model.eye_radius, rest[e]) - np.linalg.norm(model.skin - centre, axis=1)
            near = np.linalg.norm(model.rest_skin - centre, axis=1) < model.eye_radius + model.config['eyes']['guard_margin_cm']
            assert depth[near].max() < 0.06, (values, e, depth[near].max())


SIGNATURES = {'joy': ['AU06', 'AU12'], 'surprise': ['AU01', 'AU02', 'AU05', 'AU26'],
              'anger': ['AU04', 'AU07', 'AU23'], 'sadness': ['AU01', 'AU04', 'AU15'],
              'disgust': ['AU09', 'AU10', 'AU15'], 'fear': ['AU01', 'AU02', 'AU04', 'AU05', 'AU20', 'AU26']}


@pytest.fixture(scope='module')
def extracted(model):
    from face_controller.face_pipeline import rendered_neutral_features
    from face_perception.extractor import AUExtractor
    from face_sim.renderer import FaceRenderer
    renderer = FaceRenderer(256, 256, model=model)
    # the face's neutral render is the neutral its relative features (AU17's chin) are read against
    extractor = AUExtractor(running_mode='image', neutral=rendered_neutral_features(model, renderer))

    def aus(a):
        model.reset()
        model.settle(a)
        found = extractor.extract_mean(renderer.render())    # mean over pixel shifts: the detector's jitter
        assert found is not None
        return found[0]

    return aus, aus(neutral_activation())


# Fear failed here from session 9 to 15 (an xfail): our extractor read its brows under .1 over neutral with the
# fold shading (session 15's face: AU02 +.08, AU01 +.57), where OpenFace reads over 2. With session 16's mouth (the
# corners held as the jaw opens) it reads AU02 +.11, AU01 +.63: AU02 passes by .01.
@pytest.mark.parametrize('expression', list(SIGNATURES))
def test_expression_presets_show_facs_signature(extracted, expression):
    from face_sim.expressions import expression_activation
    aus, neutral = extracted
    found = aus(expression_activation(expression, 1.0))
    rise = {au: found[au] - neutral[au] for au in SIGNATURES[expression]}
    assert all(v > 0.1 for v in rise.values()), rise


def _au_muscles():
    from face_sim.muscles import load_muscle_config
    return load_muscle_config()['au_muscles']


def test_a_blink_closes_the_lid_without_holding_up_the_brow(model, extracted):
    """The pretarsal orbicularis (AU45) turns the upper lid down over the eyeball; it neither holds the lid
    open nor the brow up. A light blink with the brow lowerers (AU04 with AU07, as in anger) keeps what a
    reader sees of the lowered brow (until session 24 a blink of .1 pinned the lid region near rest and our
    extractor's AU04 fell from 1.28 to .30) and the lid at least as low as the lowerers alone put it."""
    aus, neutral = extracted
    lowerers = {'corrugator_supercilii': 1.0, 'depressor_supercilii': 1.0, 'procerus': 1.0}
    with_blink = {**lowerers, 'orbicularis_oculi_pretarsalis': 0.2}
    lowered = aus(activation_from_dict(lowerers))['AU04'] - neutral['AU04']
    assert lowered > 0.5
    assert aus(activation_from_dict(with_blink))['AU04'] - neutral['AU04'] > 0.7 * lowered
    lid = _displacement(model, lowerers, 159)[1]
    assert _displacement(model, with_blink, 159)[1] < lid + 0.01
    assert _displacement(model, {'orbicularis_oculi_pretarsalis': 0.5}, 159)[1] < -0.1


@pytest.mark.parametrize('au', list(_au_muscles()))
def test_muscles_serving_an_au_raise_it(extracted, au):
    """Each of the 17 AUs rises clearly over neutral when its own muscles (config/face/muscles.yaml,
    au_muscles) contract fully, and more than at a quarter of that (benchmarks/face_consistency.py
    measures the whole curve)."""
    aus, neutral = extracted
    muscles = _au_muscles()[au]
    rise = [aus(activation_from_dict({m: level for m in muscles}))[au] - neutral[au] for level in (0.25, 1.0)]
    assert rise[1] > 0.1 and rise[1] > rise[0], (au, muscles, rise)


def test_reduced_face_is_fitted_to_this_face_and_stays_near_its_solve(model):
    """The shipped reduced face (face_sim/data/reduced_face.npz) belongs to today's config/face (a changed
    face refuses it: refit with `python -m face_controller.reduced_face_fit`), and on draws of the training
    sampler it never fitted (seed 777) it shows the full solve's surface: median node distance well under
    a millimetre, 99 % of the nodes within about one; the same on draws of the expression network's own
    outputs (the live graph's activations)."""
    from face_controller.expressions import ExpressionSampler
    from face_controller.network import ExpressionNetwork, default_weights_path
    from face_controller.reduced_face_fit import distance_report, network_draw
    from face_sim.reduced_face import ReducedFace
    reduced = ReducedFace(model)

    def distances(activations):
        """Median over the draws of each draw's median and 99th-percentile node distance (mm) from a
        200-iteration settle from rest (reduced_face_fit.distance_report)."""
        activations = list(activations)
        skins = []
        for activation in activations:
            model.reset()
            skins.append(model.settle(activation, max_iterations=200).copy())
        model.reset()
        report = distance_report(reduced, activations, skins)
        return report['node_median_mm'], report['node_p99_mm_median']

    sampler = ExpressionSampler(ACTUATOR_NAMES, MUSCLE_NAMES)
    median, p99 = distances(sampler.sample(np.random.default_rng([777, i]), sampler.label_of(i, 1))[0]
                            for i in range(6))
    assert median < 0.3, f'median node distance {median:.3f} mm'
    assert p99 < 1.5, f'99th-percentile node distance {p99:.2f} mm'
    # the live graph's activations are the network's, far denser than the sampler's draws: session 19's fit,
    # made on the sampler's alone, gives .40 / 1.87 mm here (and .41 mm at the median node on a real transfer,
    # docs/graph.md)
    network = ExpressionNetwork.load(default_weights_path())
    median, p99 = distances(network_draw(network, np.random.default_rng([777, i, 1])) for i in range(6))
    assert median < 0.3, f'network draws: median node distance {median:.3f} mm'
    assert p99 < 1.6, f'network draws: 99th-percentile node distance {p99:.2f} mm'
    # the jaw's pose (the teeth the renderer draws) is the full model's
    jaw_open = neutral_activation()
    jaw_open[N_MUSCLES] = 1.0
    reduced.step(jaw_open)
    R, t = reduced.jaw_pose
    assert np.allclose(R, model.jaw_transform(1.0, 0.5, 0.5)[0]) and not np.allclose(R, np.eye(3))


def test_reduced_face_refuses_a_fit_of_another_face(model, tmp_path):
    import json
    from face_sim.reduced_face import DEFAULT_PATH, ReducedFace
    with np.load(DEFAULT_PATH) as f:
        arrays = {k: f[k] for k in f.files}
    info = json.loads(str(arrays['info']))
    info['config_sha256']['face/tissue.yaml'] = '0' * 64
    arrays['info'] = json.dumps(info)
    stale = tmp_path / 'stale.npz'
    np.savez(stale, **arrays)
    with pytest.raises(ValueError, match=r'stale\.npz was fitted to another face: config/face/tissue\.yaml changed'):
        ReducedFace(model, stale)
    with pytest.raises(FileNotFoundError, match='no reduced-face fit'):
        ReducedFace(model, tmp_path / 'missing.npz')
