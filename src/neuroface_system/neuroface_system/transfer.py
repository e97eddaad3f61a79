"""Offline expression + head-pose transfer: source frames -> AUs and head pose -> network -> face
tissue, neck under its voluntary and reflex controllers -> rendered face; AUs read back from the
render with the same extractor. ROS-free: the `neuroface transfer` command and the demo use it."""
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from face_sim.muscles import neutral_activation

from neck_controller.head_target import (RenderPoseCalibration, face_rotation_from_neck,
                                         neck_euler_from_camera_rotation, neck_target_from_camera_rotation)

HEAD_ANGLES = ('yaw', 'pitch', 'roll')


def neck_target_from_source_pose(pose_euler):
    """OpenFace pose_Rx/Ry/Rz (rad) of the source -> neck (yaw, pitch, roll) target in rad."""
    from face_perception.head_pose import rotation_from_euler_xyz
    return neck_target_from_camera_rotation(rotation_from_euler_xyz(*pose_euler))


def head_euler_from_pose(pose_euler):
    """OpenFace pose_Rx/Ry/Rz (rad) -> (yaw, pitch, roll) in rad in the neck's convention, unclamped: how
    the source's and the render's re-extracted head poses are compared."""
    from face_perception.head_pose import rotation_from_euler_xyz
    return neck_euler_from_camera_rotation(rotation_from_euler_xyz(*pose_euler))


def head_pose_table(result):
    """(source, render) head (yaw, pitch, roll) in degrees per frame, NaN where that side has no face."""
    def table(results):
        return np.array([np.rad2deg(head_euler_from_pose(r.pose_euler)) if r.success else np.full(3, np.nan)
                         for r in results]).reshape(-1, 3)
    return table(result.source_results), table(result.transfer_results)


@dataclass
class TransferResult:
    frames: int
    source_results: list
    transfer_results: list
    activations: np.ndarray
    head_targets_deg: np.ndarray
    head_actual_deg: np.ndarray
    timestamps: np.ndarray
    neutral_result: object = None   # the neutral face held still (frontal), read like the renders: skill's baseline
    head_commands_deg: np.ndarray = None   # what the neck was told: the target through the render-pose calibration
    pose_calibration: dict = None


class Transfer:
    """Holds one face model, renderer and neck simulation; `run` transfers a frame sequence and reads
    the renders back with an extractor of its own."""

    def __init__(self, network=None, size=256, use_neck=True):
        from face_controller.network import ExpressionNetwork, default_weights_path
        from face_sim.renderer import FaceRenderer
        from face_sim.tissue import FaceModel
        self.network = network or ExpressionNetwork.load(default_weights_path())
        self.model = FaceModel()
        self.renderer = FaceRenderer(size, size, model=self.model)
        from face_controller.face_pipeline import render_neutral
        from face_perception.extractor import neutral_features
        self.neutral_image = render_neutral(self.model, self.renderer)
        self.neutral_features = neutral_features(self.neutral_image, 'the rendered neutral face')
        self.neck = None
        self.pose_calibration = RenderPoseCalibration()   # identity: the source pose is the neck's command
        self.pose_reading = None                            # how the extractor reads the render's pose
        if use_neck:
            from neck_controller.simulation import NeckSimulation
            self.neck = NeckSimulation()
            from neuroface.paths import load_config
            calibration = load_config('neck/head_target.yaml')['render_pose_calibration']
            if calibration['measure'] or calibration['apply']:
                self.pose_reading = self.calibrate_render_pose(np.deg2rad(calibration['poses_deg']))
                if calibration['apply']:
                    self.pose_calibration = self.pose_reading

    def calibrate_render_pose(self, poses):
        """Render the neutral face at the neck poses `poses` (n, 3 rad), read each back with an image-mode
        extractor, fit read = G commanded + c (RenderPoseCalibration). Leaves the model at rest."""
        from face_perception.extractor import AUExtractor
        from neck_controller.posture import euler_to_matrix
        self.model.reset()
        self.model.settle(neutral_activation())
        commanded, read = [], []
        with AUExtractor(running_mode='image', neutral=self.neutral_features) as reader:
            for pose in poses:
                image = self.renderer.render(head_rotation=face_rotation_from_neck(euler_to_matrix(pose)))
                found = reader.extract(image)
                if found.success:
                    commanded.append(pose)
                    read.append(head_euler_from_pose(found.pose_euler))
        self.model.reset()
        if len(read) < 4:
            raise RuntimeError(f'the extractor found the face in {len(read)} of {len(poses)} pose-calibration renders')
        return RenderPoseCalibration.fit(commanded, read)

    def run(self, frames, source_results, fps, still=False, progress=True, on_pair=None):
        """Transfer frame i of the iterable `frames` using `source_results[i]`; `on_pair(source,
        portrait)` gets each source frame with the render seen through the portrait camera, as it is made
        (nothing is kept but the per-frame results; the extractor reads the main view)."""
        from tqdm import tqdm
        from face_controller.evaluation import network_inputs
        from neck_controller.posture import matrix_to_euler
        good = [i for i, r in enumerate(source_results) if r.success]
        count = len(source_results)
        activations = np.tile(neutral_activation(), (count, 1))
        if good:
            aus = np.array([source_results[i].au_vector() for i in good])
            # the thesis normalizes each AU over all frames of the input (a still: the training set's range)
            activations[good] = self.network.activations(network_inputs(aus, self.network, normalize=True))
        last = neutral_activation()
        pending, targets, commands, actual = [], [], [], []
        target = np.zeros(3)
        command = np.zeros(3)
        # The renders are read back by a second extractor in a worker thread: MediaPipe and the face
        # solve both release the GIL, so reading frame i overlaps solving frame i + 1.
        from face_controller.face_pipeline import label_mapping
        from face_perception.extractor import AUExtractor
        render_mapping = label_mapping(self.network)   # the mapping its training renders were read with
        reader = AUExtractor(running_mode='image' if still else 'video', neutral=self.neutral_features,
                             mapping=render_mapping)
        with reader, ThreadPoolExecutor(max_workers=1) as worker:  # one worker: frames read in order
            for i, frame in tqdm(zip(range(count), frames), total=count, desc='transfer', unit='frame',
                                 disable=not progress):
                if source_results[i].success:
                    last = activations[i]
                    target = neck_target_from_source_pose(source_results[i].pose_euler)
                    command = self.pose_calibration.command_for(head_euler_from_pose(source_results[i].pose_euler))
                activations[i] = last  # a frame without a face holds the last good expression and pose
                head, neck_angles = np.eye(3), None
                if self.neck is not None:
                    self.neck.set_target(*command, degrees=False)
                    self.neck.run_for(1.0 if still else 1.0 / fps)
                    head = face_rotation_from_neck(self.neck.head_matrix())
                    neck_angles = self.neck.data.qpos.copy()   # the neck's skin on the simulated vertebrae
                    actual.append(np.rad2deg(matrix_to_euler(self.neck.head_matrix())))
                else:
                    actual.append(np.zeros(3))
                targets.append(np.rad2deg(target))
                commands.append(np.rad2deg(command))
                if still:
                    self.model.settle(activations[i])
                else:
                    self.model.step(activations[i])
                image = self.renderer.render(head_rotation=head, neck_angles=neck_angles)
                if on_pair is not None:
                    on_pair(frame, self.renderer.portrait())
                pending.append(worker.submit(reader.extract, image, None if still else i * 1000.0 / fps))
            transferred = [future.result() for future in pending]
        if len(transferred) != count:
            raise ValueError(f'the input gave {len(transferred)} frames on its second reading, {count} on its first')
        with AUExtractor(running_mode='image', neutral=self.neutral_features, mapping=render_mapping) as still_reader:
            neutral_result = still_reader.extract(self.neutral_image)
        return TransferResult(count, source_results, transferred, activations, np.array(targets), np.array(actual),
                              np.arange(count) / fps, neutral_result, np.array(commands).reshape(-1, 3),
                              None if self.pose_reading is None else
                              dict(self.pose_reading.summary(), applied=self.pose_calibration is self.pose_reading))


def side_by_side_frame(source, render, height=360):
    import cv2
    scale = height / source.shape[0]
    left = cv2.resize(source, (int(round(source.shape[1] * scale)), height))
    right = cv2.resize(render, (height, height))
    return np.hstack([left, right])


class _Mp4:
    """An mp4 written frame by frame to a .part file, renamed to its name only once complete."""

    def __init__(self, path, fps):
        self.path, self.fps = Path(path), fps
        self.partial = self.path.with_name(self.path.stem + '.part.mp4')
        self.writer = None

    def write(self, rgb):
        import cv2
        if self.writer is None:
            h, w = rgb.shape[:2]
            self.writer = cv2.VideoWriter(str(self.partial), cv2.VideoWriter_fourcc(*'mp4v'), self.fps, (w, h))
        self.writer.write(np.ascontiguousarray(rgb[:, :, ::-1]))

    def close(self):
        if self.writer is not None:
            self.writer.release()
            self.partial.replace(self.path)


class SideBySideWriter:
    """source | transferred pairs and the render alone at its full resolution (`avatar`), written as they
    come: mp4s for a video, PNG grids for stills (an image set is small enough to hold)."""

    def __init__(self, out, fps, still):
        self.out, self.fps, self.still = Path(out), fps, still
        self.out.mkdir(parents=True, exist_ok=True)
        suffix = '.png' if still else '.mp4'
        self.path = self.out / f'side_by_side{suffix}'
        self.avatar_path = self.out / f'avatar{suffix}'
        self.pairs, self.renders = [], []
        if not still:
            self.videos = (_Mp4(self.path, fps), _Mp4(self.avatar_path, fps))

    def add(self, source, render):
        pair = side_by_side_frame(source, render)
        if self.still:
            self.pairs.append(pair)
            self.renders.append(render)
        else:
            self.videos[0].write(pair)
            self.videos[1].write(render)

    def close(self):
        import cv2
        if self.still and self.pairs:
            width = max(p.shape[1] for p in self.pairs)
            grid = np.vstack([np.pad(p, ((0, 0), (0, width - p.shape[1]), (0, 0))) for p in self.pairs])
            cv2.imwrite(str(self.path), grid[:, :, ::-1])
            cv2.imwrite(str(self.avatar_path), np.hstack(self.renders)[:, :, ::-1])
        elif not self.still:
            for video in self.videos:
                video.close()
        return self.path


def write_outputs(out, result, names, still, side_path, avatar_path=None, source_aus_from='neuroface extractor'):
    """AU CSVs, activations CSV, evaluation summary, AU plot (the side-by-side is SideBySideWriter's).
    `source_aus_from` says who read the source's AUs (an OpenFace CSV's path with `transfer --aus`);
    the transferred side is always read by our extractor."""
    import csv
    import json

    from face_controller.evaluation import mse_table, skill_table
    from face_perception.action_units import AU_NAMES
    from face_perception.openface_csv import result_row, write_openface_csv
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    stamps = result.timestamps
    write_openface_csv(out / 'source_aus.csv', [result_row(i + 1, 0.0 if still else stamps[i], r)
                                                for i, r in enumerate(result.source_results)])
    write_openface_csv(out / 'transferred_aus.csv', [result_row(i + 1, 0.0 if still else stamps[i], r)
                                                     for i, r in enumerate(result.transfer_results)])
    with open(out / 'activations.csv', 'w', newline='') as handle:
        writer = csv.writer(handle)
        writer.writerow(['frame', 'timestamp'] + list(names) + ['head_target_yaw', 'head_target_pitch',
                        'head_target_roll', 'head_yaw', 'head_pitch', 'head_roll'])
        for i in range(result.frames):
            writer.writerow([i + 1, f'{stamps[i]:.3f}'] + [f'{v:.4f}' for v in result.activations[i]]
                            + [f'{v:.2f}' for v in result.head_targets_deg[i]] + [f'{v:.2f}' for v in result.head_actual_deg[i]])
    source_pose, render_pose = head_pose_table(result)
    commands = result.head_commands_deg if result.head_commands_deg is not None else result.head_targets_deg
    with open(out / 'head_pose.csv', 'w', newline='') as handle:
        writer = csv.writer(handle)
        writer.writerow(['frame', 'timestamp'] + [f'{side}_{a}' for side in ('source', 'neck_command', 'neck', 'render')
                                                  for a in HEAD_ANGLES])
        for i in range(result.frames):
            writer.writerow([i + 1, f'{stamps[i]:.3f}'] + [f'{v:.2f}' for v in np.concatenate(
                [source_pose[i], commands[i], result.head_actual_deg[i], render_pose[i]])])
    both = [i for i in range(result.frames) if result.source_results[i].success and result.transfer_results[i].success]
    summary = {'frames': result.frames, 'source_faces': sum(r.success for r in result.source_results),
               'transfer_faces': sum(r.success for r in result.transfer_results), 'side_by_side': str(side_path),
               'source_aus_from': str(source_aus_from), 'transferred_aus_from': 'neuroface extractor'}
    if avatar_path is not None:
        summary['avatar'] = str(avatar_path)
    if both:
        src = np.array([result.source_results[i].au_vector() for i in both])
        dst = np.array([result.transfer_results[i].au_vector() for i in both])
        summary['au_mse'] = mse_table(src, dst)
        if result.neutral_result is not None and result.neutral_result.success:
            summary['au_skill'] = skill_table(src, dst, result.neutral_result.au_vector())
        if len(both) >= 2:
            summary['au_correlation'] = {au: (round(float(np.corrcoef(src[:, k], dst[:, k])[0, 1]), 3)
                                              if src[:, k].std() > 0 and dst[:, k].std() > 0 else None)
                                         for k, au in enumerate(AU_NAMES)}
        commands = result.head_commands_deg if result.head_commands_deg is not None else result.head_targets_deg
        tracking = np.abs(commands[both] - result.head_actual_deg[both])
        summary['head_yaw_tracking_error_deg_median'] = round(float(np.median(tracking[:, 0])), 2)
        summary['head_tracking_error_deg_median'] = {a: round(float(np.median(tracking[:, k])), 2)
                                                     for k, a in enumerate(HEAD_ANGLES)}
        summary['head_pose'] = head_pose_summary(source_pose[both], render_pose[both])
        if result.pose_calibration is not None:
            summary['head_pose']['render_pose_calibration'] = result.pose_calibration
        if not still:
            plot_au_curves(out / 'au_curves.png', stamps[both], src, dst, source_pose[both], render_pose[both],
                           result.head_actual_deg[both])
            summary['au_plot'] = str(out / 'au_curves.png')
    (out / 'summary.json').write_text(json.dumps(summary, indent=1))
    return summary


def read_both_halves(binary, frames, video, avatar_path, renders=None):
    """Both halves of a transfer read by OpenFace (face_perception.openface_reader): a video source and
    `avatar_path` with `-f` (its dynamic models, landmarks tracked), otherwise the source `frames()` and the
    renders (`renders`, or avatar_path's frames) as stills.  Per-AU r and MSE over the frames with a face on
    both sides, and the median r over the AUs."""
    from face_controller.evaluation import mse_table
    from face_perception.action_units import AU_NAMES
    from face_perception.openface_reader import (au_matrix, read_frames_with_openface,
                                                 read_video_with_openface)
    if video is not None:
        source, source_ok = au_matrix(read_video_with_openface(binary, video))
        avatar, avatar_ok = au_matrix(read_video_with_openface(binary, avatar_path))
        mode = 'video (-f, dynamic AU models)'
    else:
        if renders is None:
            import cv2
            capture = cv2.VideoCapture(str(avatar_path))
            renders = []
            while True:
                ok, bgr = capture.read()
                if not ok:
                    break
                renders.append(np.ascontiguousarray(bgr[:, :, ::-1]))
        source, source_ok = au_matrix(read_frames_with_openface(binary, list(frames())))
        avatar, avatar_ok = au_matrix(read_frames_with_openface(binary, renders))
        mode = 'stills (-fdir, static AU models)'
    n = len(avatar)                       # a video source may run on past --max-frames
    both = source_ok[:n] & avatar_ok
    result = {'reader': f'openface:{binary}', 'mode': mode, 'frames': int(n), 'faces_on_both_sides': int(both.sum())}
    if both.sum() >= 1:
        src, dst = source[:n][both], avatar[both]
        result['au_mse'] = mse_table(src, dst)
        if both.sum() >= 2:
            r = {au: (round(float(np.corrcoef(src[:, k], dst[:, k])[0, 1]), 3)
                      if src[:, k].std() > 0 and dst[:, k].std() > 0 else None) for k, au in enumerate(AU_NAMES)}
            result['au_correlation'] = r
            values = [v for v in r.values() if v is not None]
            result['median_au_correlation'] = round(float(np.median(values)), 3) if values else None
    return result


def head_pose_summary(source_deg, render_deg):
    """Per angle: median, 90th percentile and mean signed error (source - render, deg) over the frames
    given (a face on both sides), and the correlation of the two curves."""
    out = {'frames': int(len(source_deg)), 'convention': 'neck yaw/pitch/roll (deg): intrinsic z-y-x, REP-103 axes; '
           'pitch + nose down, roll + right ear down; both sides read by our extractor'}
    for k, angle in enumerate(HEAD_ANGLES):
        diff = source_deg[:, k] - render_deg[:, k]
        r = (round(float(np.corrcoef(source_deg[:, k], render_deg[:, k])[0, 1]), 3)
             if len(diff) >= 2 and source_deg[:, k].std() > 0 and render_deg[:, k].std() > 0 else None)
        out[angle] = {'median_abs_error_deg': round(float(np.median(np.abs(diff))), 2),
                      'p90_abs_error_deg': round(float(np.percentile(np.abs(diff), 90)), 2),
                      'mean_signed_error_deg': round(float(diff.mean()), 2),
                      'source_range_deg': [round(float(source_deg[:, k].min()), 1), round(float(source_deg[:, k].max()), 1)],
                      'correlation': r}
    return out


def plot_au_curves(path, t, source, transferred, source_pose=None, render_pose=None, neck_pose=None,
                   aus=('AU01', 'AU04', 'AU06', 'AU12', 'AU25', 'AU26')):
    """AU curves, source against transferred; with the poses, yaw / pitch / roll below them: the source's,
    the one re-extracted from the render, and the neck's own."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    from face_perception.action_units import AU_NAMES
    angles = HEAD_ANGLES if source_pose is not None else ()
    fig, axes = plt.subplots(len(aus) + len(angles), 1, figsize=(8, 1.6 * (len(aus) + len(angles))), sharex=True)
    for ax, au in zip(axes, aus):
        k = AU_NAMES.index(au)
        ax.plot(t, source[:, k], label='source')
        ax.plot(t, transferred[:, k], label='transferred')
        ax.set_ylabel(au)
        ax.set_ylim(0, 5)
    for k, (ax, angle) in enumerate(zip(axes[len(aus):], angles)):
        ax.plot(t, source_pose[:, k], label='source')
        ax.plot(t, render_pose[:, k], label='re-extracted from the render')
        if neck_pose is not None:
            ax.plot(t, neck_pose[:, k], color='0.5', lw=0.8, ls='--', label='neck')
        ax.set_ylabel(f'{angle} (deg)')
        if k == 0:
            ax.legend(loc='upper right', ncol=3, fontsize=7)
    axes[0].legend(loc='upper right', ncol=2)
    axes[-1].set_xlabel('time (s)')
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
