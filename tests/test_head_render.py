"""The head around the face (issue 18): the cranium shell joined to the face's boundary without a gap,
the neck's skin on the neck model's bodies, and a full head our extractor finds at the poses of the
contact sheet."""
import os

import numpy as np
import pytest

os.environ.setdefault('NUMBA_NUM_THREADS', '1')

from face_sim.muscles import activation_from_dict, neutral_activation


@pytest.fixture(scope='module')
def model():
    from face_sim.tissue import FaceModel
    return FaceModel()


def _head_config(**changes):
    from face_sim.head_scene import load_head_config
    cfg = dict(load_head_config(), enabled=True)
    cfg.update(changes)
    return cfg


@pytest.fixture(scope='module')
def green_wall_renderer(model):
    from face_sim.renderer import FaceRenderer
    wall = {'distance_cm': 45.0, 'top': [0, 255, 0], 'bottom': [0, 255, 0]}
    return FaceRenderer(256, 256, model=model, head_config=_head_config(backdrop=wall))


def test_shell_starts_on_the_face_boundary(model, green_wall_renderer):
    """The shell's first ring is the face's outer boundary loop, drawn at the face's own current vertices
    (the jaw open moves them), so the two meshes share their seam exactly."""
    from face_sim.mesh import FACE_OVAL
    from face_sim.render_command import head_rotation
    scene = green_wall_renderer.head_scene
    assert set(FACE_OVAL) <= set(scene.loop.tolist()) and len(scene.loop) == 2 * len(FACE_OVAL)
    model.reset()
    model.settle(activation_from_dict({'jaw_rotation': 1.0}))
    rotation = head_rotation(30, -10)
    green_wall_renderer.render(head_rotation=rotation)
    pose, _, _ = scene.head_pose(rotation)
    drawn = scene._moving.buffer[:len(scene.loop), 0:3]
    expected = model.skin[scene.loop] @ pose[:3, :3].T + pose[:3, 3]
    assert np.abs(drawn - expected).max() < 1e-4
    assert np.abs(model.skin[scene.loop] - model.rest_skin[scene.loop]).max() > 0.05   # the seam did move


@pytest.mark.parametrize('yaw, pitch, expression', [(0, 0, 'neutral'), (40, 0, 'jaw'), (-40, 25, 'neutral'),
                                                    (25, -25, 'jaw'), (90, 0, 'neutral'), (180, 0, 'neutral')])
def test_no_wall_shows_through_the_head(model, green_wall_renderer, yaw, pitch, expression):
    """No pixel of the (pure green) wall is enclosed by the head, neck and shirt: no gap at the seam, behind
    the ears or where the neck meets the head, at any pose, with the jaw shut or open."""
    from scipy.ndimage import binary_fill_holes
    from face_sim.render_command import head_rotation
    model.reset()
    model.settle(activation_from_dict({'jaw_rotation': 1.0}) if expression == 'jaw' else neutral_activation())
    image = green_wall_renderer.render(head_rotation=head_rotation(yaw, pitch)).astype(int)
    wall = (image[..., 1] > 200) & (image[..., 0] < 60) & (image[..., 2] < 60)
    # the shirt runs off the bottom edge: close the figure there so that it encloses what it should
    body = ~wall
    body[-1, :] = True
    enclosed = binary_fill_holes(body) & wall
    assert enclosed.sum() == 0, f'{enclosed.sum()} wall pixels inside the head at yaw {yaw} pitch {pitch}'
    assert body.mean() > 0.35       # a head and shoulders, not a mask


def test_neck_skin_follows_the_vertebrae(model, green_wall_renderer):
    """Skinning weights over base, C7..C1 and the skull sum to 1; skin on the base stays put, skin bound to
    one vertebra moves rigidly with it, and a neck joint state moves the neck's skin as its bodies move."""
    from face_sim.render_command import head_rotation
    scene = green_wall_renderer.head_scene
    neck, kin = scene.neck, scene.kinematics
    assert kin.body_names == ['base', 'C7', 'C6', 'C5', 'C4', 'C3', 'C2', 'C1', 'skull']
    assert np.allclose(neck.weights.sum(axis=1), 1.0) and neck.weights.min() >= 0
    model.reset()
    model.settle(neutral_activation())
    q = np.zeros(24)
    q[3 * 1 + 1] = np.radians(15.0)        # C6 flexion
    q[3 * 6] = np.radians(20.0)            # C1 axial rotation
    rotations, positions = kin.poses(q)
    green_wall_renderer.render(head_rotation=rotations[-1], neck_angles=q)
    moved = scene.neck_now - neck.vertices
    on_base = neck.weights[:, 0] > 0.999
    assert on_base.any() and np.abs(moved[on_base]).max() < 1e-9
    rel, t = kin.skinning_transforms(rotations, positions)
    for body in range(1, 9):
        rigid = neck.weights[:, body] > 0.999
        if rigid.any():
            np.testing.assert_allclose(scene.neck_now[rigid], neck.vertices[rigid] @ rel[body].T + t[body], atol=1e-9)
    assert np.linalg.norm(moved, axis=1).max() > 1.0
    # without joint angles the head rotation is shared among the vertebrae: the neck turns with the head
    green_wall_renderer.render(head_rotation=head_rotation(40, 0))
    top = neck.weights[:, -3:].sum(axis=1) > 0.5
    turned = scene.neck_now[top] - neck.vertices[top]
    assert np.linalg.norm(turned, axis=1).mean() > 0.5


def test_head_switch_off_draws_the_mask_alone(model):
    from face_sim.renderer import FaceRenderer, load_render_config
    renderer = FaceRenderer(64, 64, model=model, head_config=_head_config(enabled=False))
    assert renderer.head_scene is None
    model.reset()
    image = renderer.render()
    background = np.round(255 * np.asarray(load_render_config()['background'])).astype(int)
    assert np.abs(image[0, 0].astype(int) - background).max() <= 1


def test_full_head_found_at_the_sheet_corners(model):
    """Our extractor finds the full head at the contact sheet's extreme poses (benchmarks/head_sheet.py
    runs the whole grid with every preset)."""
    from face_perception.extractor import AUExtractor
    from face_sim.expressions import expression_activation
    from face_sim.render_command import head_rotation
    from face_sim.renderer import FaceRenderer
    renderer = FaceRenderer(256, 256, model=model, head_config=_head_config())
    missed = []
    with AUExtractor(running_mode='image') as extractor:
        for name in ('neutral', 'surprise'):
            model.reset()
            model.settle(neutral_activation() if name == 'neutral' else expression_activation(name, 1.0))
            for yaw in (-40, 40):
                for pitch in (-25, 25):
                    if not extractor.extract(renderer.render(head_rotation=head_rotation(yaw, pitch))).success:
                        missed.append((name, yaw, pitch))
    assert not missed


def test_the_lean_draw_gives_pyrenders_image_bit_for_bit(model):
    """renderer._LeanForwardPass draws every frame after the first; the image is pyrender's own pass's, at random
    expressions and head turns, for the full head and the mask alone, and when another scene has drawn in the
    process's GL context in between (pyrender then unloads this scene's meshes: the frame falls back to its pass)."""
    from face_sim.renderer import FaceRenderer
    rng = np.random.default_rng(15)
    full = FaceRenderer(96, 96, model=model)
    mask = FaceRenderer(80, 80, model=model, head_config=_head_config(enabled=False))
    for trial in range(3):
        model.reset()
        model.step(np.clip(neutral_activation() + rng.uniform(0.0, 0.7, neutral_activation().shape), 0.0, 1.0))
        q = rng.normal(size=4) * [1.0, 0.15, 0.15, 0.15] + [3.0, 0, 0, 0]
        for renderer in (full, mask):
            renderer.lean, renderer._lean = False, None
            reference = renderer.render(head_rotation=q / np.linalg.norm(q))
            renderer.lean = True
            renderer.render(head_rotation=q / np.linalg.norm(q))        # pyrender's pass, then the lean one is built
            assert renderer._lean is not None
            lean = renderer.render(head_rotation=q / np.linalg.norm(q))
            assert np.array_equal(lean, reference), (trial, renderer.head_scene is not None)
        # the other renderer drew last: this frame goes through pyrender's pass again, the same image
        again = full.render(head_rotation=q / np.linalg.norm(q))
        assert np.array_equal(again, full.render(head_rotation=q / np.linalg.norm(q)))
