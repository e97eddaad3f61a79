"""Ids for every face in view: frame-to-frame association of face boxes, no ROS.

A face keeps its id while it stays in view: each frame's boxes are matched to the tracked faces by
the distance between box centres relative to the box diagonal, and by size (closest pairs first).
A tracked face missing from up to `retention_frames` frames in a row keeps its id (MediaPipe misses
a frame now and then); after that it is dropped, and a face seen again later gets a new id. Ids are
'f' + a 4-digit counter from 1 ('f0001', 'f0002', ...), never reused within one tracker (REP-155
asks for ids unique over a run; random strings would make replays differ).
"""
from dataclasses import dataclass

import numpy as np


@dataclass
class Track:
    id: str
    box: tuple                # (x0, y0, x1, y1) pixels, the last detection
    first_frame: int          # frame number of its first detection
    last_frame: int           # frame number of its last detection
    detection: int = -1       # index into this frame's detections, -1 when not seen this frame

    @property
    def visible(self):
        return self.detection >= 0


class FaceTracker:
    """update(boxes) once per frame -> the tracks, detected ones first in detection order."""

    def __init__(self, max_centre_distance=0.5, max_scale_change=1.5, retention_frames=4, id_prefix='f'):
        if not max_centre_distance > 0:
            raise ValueError(f'max_centre_distance must be > 0, got {max_centre_distance}')
        if not max_scale_change >= 1:
            raise ValueError(f'max_scale_change must be >= 1, got {max_scale_change}')
        if int(retention_frames) != retention_frames or retention_frames < 0:
            raise ValueError(f'retention_frames must be a whole number >= 0, got {retention_frames}')
        self.max_centre_distance = float(max_centre_distance)
        self.max_scale_change = float(max_scale_change)
        self.retention_frames = int(retention_frames)
        self.id_prefix = id_prefix
        self.tracks = []
        self.frame = -1
        self._next_id = 1

    def _new_id(self):
        face_id = f'{self.id_prefix}{self._next_id:04d}'
        self._next_id += 1
        return face_id

    def _cost(self, track_box, box):
        """Centre distance over the tracked box's diagonal, or None where the pair cannot match."""
        tw, th = track_box[2] - track_box[0], track_box[3] - track_box[1]
        w, h = box[2] - box[0], box[3] - box[1]
        if min(tw, th, w, h) <= 0:
            return None
        scale = max(w / tw, tw / w, h / th, th / h)
        if scale > self.max_scale_change:
            return None
        centre = np.array([(box[0] + box[2]) / 2, (box[1] + box[3]) / 2])
        track_centre = np.array([(track_box[0] + track_box[2]) / 2, (track_box[1] + track_box[3]) / 2])
        distance = float(np.linalg.norm(centre - track_centre) / np.hypot(tw, th))
        return distance if distance <= self.max_centre_distance else None

    def update(self, boxes):
        """Associate this frame's face boxes ((x0, y0, x1, y1) each); returns every track still kept:
        first those detected now (in the order of `boxes`), then those retained unseen."""
        self.frame += 1
        boxes = [tuple(float(v) for v in box) for box in boxes]
        for box in boxes:
            if len(box) != 4 or not all(np.isfinite(box)):
                raise ValueError(f'face box {box}: expected 4 finite numbers (x0, y0, x1, y1)')
        pairs = []
        for t, track in enumerate(self.tracks):
            for d, box in enumerate(boxes):
                cost = self._cost(track.box, box)
                if cost is not None:
                    pairs.append((cost, t, d))
        matched_tracks, matched_boxes = {}, {}
        for cost, t, d in sorted(pairs):  # closest pairs first; ties by track age (older tracks first)
            if t not in matched_tracks and d not in matched_boxes:
                matched_tracks[t], matched_boxes[d] = d, t
        kept = []
        for t, track in enumerate(self.tracks):
            if t in matched_tracks:
                d = matched_tracks[t]
                track.box, track.last_frame, track.detection = boxes[d], self.frame, d
                kept.append(track)
            elif self.frame - track.last_frame <= self.retention_frames:
                track.detection = -1
                kept.append(track)
        for d, box in enumerate(boxes):
            if d not in matched_boxes:
                kept.append(Track(self._new_id(), box, self.frame, self.frame, d))
        self.tracks = kept
        return sorted(kept, key=lambda tr: (not tr.visible, tr.detection if tr.visible else 0, tr.first_frame))

    def visible(self):
        """The tracks detected in the last frame, in detection order."""
        return sorted((t for t in self.tracks if t.visible), key=lambda t: t.detection)

    def get(self, face_id):
        return next((t for t in self.tracks if t.id == face_id), None)
