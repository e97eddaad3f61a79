"""Run the main job on the default input: transfer py-feat's WolfgangLanger_Pexels.mp4 (a real face
video fetched at set-up) onto the biomechanical face and neck; see `neuroface transfer`."""


def add_arguments(parser):
    parser.add_argument('-o', '--output', default='out/demo', help='output folder (default: out/demo)')
    parser.add_argument('--max-frames', type=int, default=None, help='stop after this many frames')


def run(args):
    import argparse
    from neuroface.assets import asset_path
    from neuroface.commands import transfer
    video = asset_path('WolfgangLanger_Pexels.mp4')
    print(f'demo: transferring {video.name} into {args.output}/')
    return transfer.run(argparse.Namespace(input=str(video), output=args.output, weights=None, size=256,
                                           max_frames=args.max_frames, no_neck=False))
