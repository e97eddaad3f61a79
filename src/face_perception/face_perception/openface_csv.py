"""Read and write OpenFace FeatureExtraction CSVs (`frame, face_id, timestamp, confidence, success, pose_*, AU*_r`)."""
import csv
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from face_perception.action_units import AU_NAMES

POSE_COLUMNS = ('pose_Tx', 'pose_Ty', 'pose_Tz', 'pose_Rx', 'pose_Ry', 'pose_Rz')
AU_COLUMNS = tuple(f'{au}_r' for au in AU_NAMES)
COLUMNS = ('frame', 'face_id', 'timestamp', 'confidence', 'success') + POSE_COLUMNS + AU_COLUMNS


def result_row(frame_number, timestamp, result):
    """One CSV row (dict) from a FaceResult; frame_number is 1-based like OpenFace's."""
    row = {'frame': frame_number, 'face_id': 0, 'timestamp': f'{timestamp:.3f}',
           'confidence': f'{result.confidence:.2f}', 'success': int(result.success)}
    for name, value in zip(POSE_COLUMNS, tuple(result.translation_mm) + tuple(result.pose_euler)):
        row[name] = f'{value:.1f}' if name.startswith('pose_T') else f'{value:.3f}'
    for au in AU_NAMES:
        row[f'{au}_r'] = f'{result.aus[au]:.2f}'
    return row


def write_openface_csv(path, rows):
    """Write rows atomically (temp file + rename) with OpenFace's ', ' separator."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    partial = path.with_name(path.name + '.part')
    with open(partial, 'w', newline='') as handle:
        handle.write(', '.join(COLUMNS) + '\n')
        for row in rows:
            handle.write(', '.join(str(row.get(c, 0)) for c in COLUMNS) + '\n')
    os.replace(partial, path)


def read_openface_csv(path):
    """Rows of an OpenFace CSV (ours or OpenFace's own) as dicts of floats; AU columns that are absent are 0."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f'{path}: no such OpenFace CSV')
    with open(path, newline='') as handle:
        reader = csv.reader(handle, skipinitialspace=True)
        header = [h.strip() for h in next(reader, [])]
        if 'success' not in header or not any(c in header for c in AU_COLUMNS):
            raise ValueError(f'{path}: not an OpenFace CSV (needs success and AU*_r columns; got {header[:8]}...)')
        rows = []
        for line_number, values in enumerate(reader, start=2):
            if not values:
                continue
            if len(values) != len(header):
                raise ValueError(f'{path}:{line_number}: {len(values)} fields, header has {len(header)}')
            raw = dict(zip(header, values))
            try:
                row = {k: float(v) for k, v in raw.items()}
            except ValueError as error:
                raise ValueError(f'{path}:{line_number}: {error}') from None
            for column in AU_COLUMNS:
                row.setdefault(column, 0.0)
            row['success'] = bool(row['success'])
            rows.append(row)
    return rows


# --- OpenFace as an input: the AUs and head pose that drive the network instead of our extractor's ---

TRACK_COLUMNS = ('frame', 'timestamp', 'confidence', 'success', 'pose_Rx', 'pose_Ry', 'pose_Rz') + AU_COLUMNS
TRANSLATION_COLUMNS = ('pose_Tx', 'pose_Ty', 'pose_Tz')  # optional: 0 where absent


def _missing_note(missing):
    """'(missing: a, b, ...; how OpenFace writes them)' for the columns absent from a header."""
    shown = ', '.join(missing[:6]) + (f' and {len(missing) - 6} more' if len(missing) > 6 else '')
    hints = []
    if 'success' in missing or 'frame' in missing:
        hints.append('FaceLandmarkImg CSVs have no frame/success columns: use FeatureExtraction')
    flags = [flag for flag, prefix in (('-pose', 'pose_'), ('-aus', 'AU')) if any(c.startswith(prefix) for c in missing)]
    if flags:
        hints.append(f'FeatureExtraction writes them with {" ".join(flags)}')
    return f'(missing: {shown}' + ''.join(f'; {h}' for h in hints) + ')'


class OpenFaceCSVError(ValueError):
    """An OpenFace CSV that cannot drive the model; the message names the file, the row and the column."""


@dataclass
class OpenFaceTrack:
    """One face's AUs and head pose per frame of an OpenFace CSV, as FaceResults our extractor would give."""
    path: Path
    results: list           # FaceResult per row; success=0 rows carry no AUs and no pose, like our extractor's
    timestamps: np.ndarray  # s, the CSV's timestamp column
    rows: np.ndarray        # each result's row in the file (the header is row 1, as a spreadsheet shows it)


def read_openface_track(path, frame_count=None, fps=None, media=None, increasing_timestamps=False):
    """Read and check an OpenFace CSV (OpenFace 2.x FeatureExtraction's own or ours) for driving the model.

    Every problem is an OpenFaceCSVError naming the file, the row (the header is row 1) and the column:
    a missing column, a cell that is not a finite number, an AU outside 0-5, success not 0/1, frames not
    numbered 1, 2, 3, ... (one face per frame), timestamps going back. With `frame_count` the CSV must have
    one row per frame of the input `media` (a name for the messages); with `fps` (a video) each frame's
    timestamp must be (frame - 1) / fps within half a frame; `increasing_timestamps` requires every
    timestamp to exceed the one before (a replay at the CSV's timestamps). pose_Rx/Ry/Rz are radians in
    OpenFace's camera frame (x right, y down, z forward), the convention our extractor writes too."""
    from face_perception.extractor import FaceResult
    from face_perception.head_pose import quaternion_from_rotation, rotation_from_euler_xyz
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f'{path}: no such OpenFace CSV')
    media = media or 'the input'

    def fail(row, column, message):
        where = f'row {row}' + (f', column {column}' if column else '')
        raise OpenFaceCSVError(f'{path}: {where}: {message}')

    results, timestamps, rows = [], [], []
    try:
        with open(path, newline='') as handle:
            reader = csv.reader(handle, skipinitialspace=True)
            header = [h.strip() for h in next(reader, [])]
            if not any(header):
                fail(1, None, 'empty file, no header row (expected OpenFace columns frame, timestamp, ...)')
            doubled = sorted({h for h in header if header.count(h) > 1})
            if doubled:
                fail(1, doubled[0], f'appears {header.count(doubled[0])} times in the header')
            missing = [c for c in TRACK_COLUMNS if c not in header]
            if missing:
                fail(1, missing[0], f'missing from the header {_missing_note(missing)}')
            index = {c: header.index(c) for c in TRACK_COLUMNS + TRANSLATION_COLUMNS if c in header}
            previous_time = None
            for values in reader:
                row = reader.line_num
                if not any(v.strip() for v in values):
                    continue
                if len(values) < len(header):
                    fail(row, header[len(values)], f'missing: the row has {len(values)} cells, the header {len(header)}')
                if len(values) > len(header):
                    fail(row, len(header) + 1, f'{len(values)} cells, the header has {len(header)} columns')
                cell = {}
                for column, k in index.items():
                    text = values[k].strip()
                    try:
                        value = float(text)
                    except ValueError:
                        fail(row, column, f'{text!r} is not a number')
                    if not np.isfinite(value):
                        fail(row, column, f'{text} is not a finite number')
                    cell[column] = value
                frame = len(results) + 1
                if cell['frame'] != frame:
                    fail(row, 'frame', f'frame {cell["frame"]:g}, expected {frame} (one row per frame, numbered from 1; '
                                       'a CSV of several faces must be cut to one face_id)')
                if cell['success'] not in (0.0, 1.0):
                    fail(row, 'success', f'{cell["success"]:g}, expected 0 or 1')
                if not 0.0 <= cell['confidence'] <= 1.0:
                    fail(row, 'confidence', f'{cell["confidence"]:g} is outside 0-1')
                for column in AU_COLUMNS:
                    if not 0.0 <= cell[column] <= 5.0:
                        fail(row, column, f'{cell[column]:g} is outside the 0-5 intensity scale')
                stamp = cell['timestamp']
                if stamp < 0:
                    fail(row, 'timestamp', f'{stamp:g} s is negative')
                if previous_time is not None and (stamp < previous_time or (increasing_timestamps and stamp == previous_time)):
                    fail(row, 'timestamp', f'{stamp:.3f} s after {previous_time:.3f} s: timestamps must '
                                           f'{"increase" if increasing_timestamps else "not go back"}')
                previous_time = stamp
                if cell['success']:
                    euler = tuple(cell[c] for c in ('pose_Rx', 'pose_Ry', 'pose_Rz'))
                    result = FaceResult(True, confidence=cell['confidence'],
                                        aus={au: cell[f'{au}_r'] for au in AU_NAMES}, pose_euler=euler,
                                        pose_quaternion=tuple(quaternion_from_rotation(rotation_from_euler_xyz(*euler))),
                                        translation_mm=tuple(cell.get(c, 0.0) for c in TRANSLATION_COLUMNS))
                else:  # what our extractor gives for a frame without a face (OpenFace's AUs there are its neighbours')
                    result = FaceResult(False, reason=f'OpenFace success=0 ({path.name} row {row})')
                results.append(result)
                timestamps.append(stamp)
                rows.append(row)
    except (UnicodeDecodeError, csv.Error) as error:
        raise OpenFaceCSVError(f'{path}: not a text CSV ({error})') from None
    if not results:
        fail(2, None, 'no data rows after the header')
    if frame_count is not None and len(results) != frame_count:
        frames = f'{frame_count} frame{"s" if frame_count != 1 else ""}'
        if len(results) < frame_count:
            fail(rows[-1], 'frame', f'the CSV ends at frame {len(results)}, but {media} has {frames}')
        fail(rows[frame_count], 'frame', f'frame {frame_count + 1}, but {media} has only {frames}')
    if fps:
        tolerance = 0.5 / fps + 0.0011  # half a frame, plus the CSV's 3 decimals
        expected = np.arange(len(results)) / fps
        off = np.nonzero(np.abs(np.array(timestamps) - expected) > tolerance)[0]
        if len(off):
            k = off[0]
            fail(rows[k], 'timestamp', f'{timestamps[k]:.3f} s, but frame {k + 1} of {media} is at {expected[k]:.3f} s '
                                       f'({fps:.3f} fps): the CSV is of another video or another frame rate')
    return OpenFaceTrack(path, results, np.array(timestamps), np.array(rows))
