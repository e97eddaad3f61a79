"""Read and write OpenFace FeatureExtraction CSVs (`frame, face_id, timestamp, confidence, success, pose_*, AU*_r`)."""
import csv
import os
from pathlib import Path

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
