"""Render the biomechanical face to PNG: an activation vector, a named expression, one muscle, or a
contact sheet (neutral, the six basic expressions and each muscle pair alone)."""
import json


def add_arguments(parser):
    source = parser.add_mutually_exclusive_group()
    source.add_argument('--activations', help='JSON object {muscle or pair or jaw name: value}, JSON list of 55 values, '
                        'or a CSV file whose header names actuators (first data row, or --row)')
    source.add_argument('--expression', help='preset name: joy, sadness, anger, fear, disgust, surprise')
    source.add_argument('--muscle', help='one muscle pair (e.g. zygomaticus_major) or one side (zygomaticus_major_L)')
    source.add_argument('--sheet', metavar='OUT.png', help='write a contact sheet instead of a single image')
    parser.add_argument('--row', type=int, default=0, help='data row of the --activations CSV (0-based)')
    parser.add_argument('--intensity', type=float, default=1.0, help='expression intensity in [0, 1]')
    parser.add_argument('--activation', type=float, default=1.0, help='activation of --muscle in [0, 1]')
    parser.add_argument('--output', '-o', default='out/face/render.png', help='PNG path for a single image')
    parser.add_argument('--size', default='256x256', help='WIDTHxHEIGHT (default 256x256)')
    parser.add_argument('--yaw', type=float, default=0.0, help='head yaw in degrees')
    parser.add_argument('--pitch', type=float, default=0.0, help='head pitch in degrees')


def _parse_size(text):
    try:
        w, h = (int(v) for v in text.lower().split('x'))
    except ValueError:
        raise ValueError(f'--size {text!r} is not WIDTHxHEIGHT') from None
    if not (16 <= w <= 4096 and 16 <= h <= 4096):
        raise ValueError(f'--size {text!r} is outside 16..4096')
    return w, h


def _activations_from_argument(text, row):
    import csv
    import os
    import numpy as np
    from .muscles import ACTUATOR_NAMES, activation_from_dict
    if os.path.isfile(text):
        with open(text, newline='') as f:
            rows = list(csv.DictReader(f))
        if not rows:
            raise ValueError(f'--activations {text}: no data rows')
        if not 0 <= row < len(rows):
            raise ValueError(f'--row {row} is outside 0..{len(rows) - 1}')
        values = {k: v for k, v in rows[row].items() if k in ACTUATOR_NAMES}
        if not values:
            raise ValueError(f'--activations {text}: no column names an actuator (e.g. {ACTUATOR_NAMES[0]})')
        return activation_from_dict(values)
    try:
        data = json.loads(text)
    except json.JSONDecodeError as error:
        raise ValueError(f'--activations is neither a file nor JSON: {error}') from None
    if isinstance(data, dict):
        return activation_from_dict(data)
    a = np.asarray(data, dtype=float)
    if a.shape != (len(ACTUATOR_NAMES),):
        raise ValueError(f'--activations list must have {len(ACTUATOR_NAMES)} values, got {a.size}')
    if np.any(a < 0) or np.any(a > 1) or not np.all(np.isfinite(a)):
        raise ValueError('--activations values must lie in [0, 1]')
    return a


def head_rotation(yaw_deg, pitch_deg):
    import numpy as np
    from .tissue import rotation_x, rotation_y
    return rotation_y(np.radians(yaw_deg)) @ rotation_x(np.radians(pitch_deg))


def render_activation(model, renderer, activation, rotation=None):
    model.reset()
    model.settle(activation)
    return renderer.render(head_rotation=rotation)


def contact_sheet(model, renderer, rotation=None):
    """Labelled tiles: neutral, six expressions, each muscle pair alone (both sides at 1)."""
    import numpy as np
    from PIL import Image, ImageDraw
    from .expressions import BASIC_EXPRESSIONS, expression_activation
    from .muscles import activation_from_dict, neutral_activation, pair_names
    items = [('neutral', neutral_activation())]
    items += [(name, expression_activation(name, 1.0)) for name in BASIC_EXPRESSIONS]
    items += [(name, activation_from_dict({name: 1.0})) for name in pair_names()]
    items += [('jaw_rotation', activation_from_dict({'jaw_rotation': 1.0}))]
    h, w = renderer.height, renderer.width
    cols = 6
    rows = (len(items) + cols - 1) // cols
    sheet = Image.new('RGB', (cols * w, rows * (h + 14)), (255, 255, 255))
    draw = ImageDraw.Draw(sheet)
    for k, (label, a) in enumerate(items):
        tile = render_activation(model, renderer, a, rotation)
        x, y = (k % cols) * w, (k // cols) * (h + 14)
        sheet.paste(Image.fromarray(tile), (x, y))
        draw.text((x + 3, y + h), label[:34], fill=(0, 0, 0))
    return np.asarray(sheet)


def run(args):
    import os
    from PIL import Image
    from .muscles import activation_from_dict, ACTUATOR_NAMES, pair_names
    from .expressions import expression_activation
    width, height = _parse_size(args.size)
    if args.expression is not None:
        activation = expression_activation(args.expression, args.intensity)
    elif args.muscle is not None:
        if args.muscle not in ACTUATOR_NAMES and args.muscle not in pair_names():
            raise ValueError(f'--muscle {args.muscle!r} is not a muscle, pair or jaw actuator')
        if not 0.0 <= args.activation <= 1.0:
            raise ValueError(f'--activation {args.activation} is outside [0, 1]')
        activation = activation_from_dict({args.muscle: args.activation})
    elif args.activations is not None:
        activation = _activations_from_argument(args.activations, args.row)
    elif args.sheet is None:
        activation = activation_from_dict({})
    from .renderer import FaceRenderer
    from .tissue import FaceModel
    model = FaceModel()
    renderer = FaceRenderer(width, height, model=model)
    rotation = head_rotation(args.yaw, args.pitch)
    if args.sheet is not None:
        image, path = contact_sheet(model, renderer, rotation), args.sheet
    else:
        image, path = render_activation(model, renderer, activation, rotation), args.output
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    Image.fromarray(image).save(path)
    print(path)
    return 0
