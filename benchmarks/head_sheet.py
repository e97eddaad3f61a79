"""The full head on a contact sheet: neutral and the six presets at every yaw x pitch of a grid (default
yaw -40..40, pitch -25..25 deg), each read by our extractor (image mode).  Prints one JSON object: how
many renders it found a face in, the misses, the face's height (landmarks 10 to 152) as a fraction of
the image in the frontal neutral render, and the extractor's head-pose reading against the pose given;
writes the sheet PNG (missed tiles framed red).

    python benchmarks/head_sheet.py --out out/head_sheet.png [--size 256] [--no-head] [--json]
"""
import argparse
import json
import os
import time

os.environ.setdefault('NUMBA_NUM_THREADS', '1')
import numpy as np

YAWS = (-40, -20, 0, 20, 40)
PITCHES = (-25, 0, 25)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--out', default='out/head_sheet.png', help='contact sheet PNG')
    parser.add_argument('--size', type=int, default=256, help='square render size (default 256)')
    parser.add_argument('--yaws', default=','.join(map(str, YAWS)), help='comma-separated yaw angles, deg')
    parser.add_argument('--pitches', default=','.join(map(str, PITCHES)), help='comma-separated pitch angles, deg')
    parser.add_argument('--no-head', action='store_true', help='the face mask alone (head.yaml enabled: false)')
    parser.add_argument('--json', action='store_true', help='print only the JSON object')
    args = parser.parse_args()
    from PIL import Image, ImageDraw
    from face_perception.extractor import AUExtractor
    from face_sim.expressions import BASIC_EXPRESSIONS, expression_activation
    from face_sim.head_scene import load_head_config
    from face_sim.muscles import neutral_activation
    from face_sim.render_command import head_rotation
    from face_sim.renderer import FaceRenderer
    from face_sim.tissue import FaceModel
    yaws = [float(v) for v in args.yaws.split(',')]
    pitches = [float(v) for v in args.pitches.split(',')]
    head = dict(load_head_config(), enabled=not args.no_head)
    model = FaceModel()
    renderer = FaceRenderer(args.size, args.size, model=model, head_config=head)
    expressions = [('neutral', neutral_activation())] + [(name, expression_activation(name, 1.0)) for name in BASIC_EXPRESSIONS]
    tile = args.size
    sheet = Image.new('RGB', (len(yaws) * len(pitches) * tile, len(expressions) * (tile + 14)), (255, 255, 255))
    draw = ImageDraw.Draw(sheet)
    found, missed, pose_error, face_fraction = 0, [], [], None
    start = time.perf_counter()
    with AUExtractor(running_mode='image') as extractor:
        for row, (label, activation) in enumerate(expressions):
            model.reset()
            model.settle(activation)
            col = 0
            for pitch in pitches:
                for yaw in yaws:
                    rgb = renderer.render(head_rotation=head_rotation(yaw, pitch))
                    result = extractor.extract(rgb)
                    x, y = col * tile, row * (tile + 14)
                    sheet.paste(Image.fromarray(rgb), (x, y))
                    draw.text((x + 3, y + tile), f'{label} y{yaw:+.0f} p{pitch:+.0f}', fill=(0, 0, 0))
                    if result.success:
                        found += 1
                        rx, ry, _ = np.degrees(result.pose_euler)
                        # OpenFace convention: pose_Ry = yaw (turn to the subject's left is -), pose_Rx = pitch (down +)
                        pose_error.append((ry - (-yaw), rx - pitch))
                        if label == 'neutral' and yaw == 0 and pitch == 0:
                            lm = result.landmarks
                            face_fraction = float(abs(lm[152, 1] - lm[10, 1]) / args.size)
                    else:
                        missed.append(f'{label} yaw {yaw:+.0f} pitch {pitch:+.0f}')
                        draw.rectangle([x, y, x + tile - 1, y + tile - 1], outline=(255, 0, 0), width=3)
                    col += 1
    elapsed = time.perf_counter() - start
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    sheet.save(args.out)
    total = len(expressions) * len(yaws) * len(pitches)
    err = np.array(pose_error) if pose_error else np.zeros((0, 2))
    result = {'head': not args.no_head, 'size': args.size, 'yaws_deg': yaws, 'pitches_deg': pitches,
              'expressions': [label for label, _ in expressions], 'renders': total, 'detected': found,
              'detection_rate': round(found / total, 4), 'missed': missed,
              'face_height_fraction_frontal': None if face_fraction is None else round(face_fraction, 3),
              'pose_read_minus_given_deg_median': {'yaw': round(float(np.median(err[:, 0])), 2) if len(err) else None,
                                                   'pitch': round(float(np.median(err[:, 1])), 2) if len(err) else None},
              'seconds': round(elapsed, 1), 'sheet': args.out}
    if not args.json:
        print(f'{found}/{total} detected; sheet {args.out}')
    print(json.dumps(result))


if __name__ == '__main__':
    main()
