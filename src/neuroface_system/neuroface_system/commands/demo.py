"""Run the main job on the default input: transfer py-feat's WolfgangLanger_Pexels.mp4 (a real face
video fetched at set-up) onto the biomechanical face and neck; see `neuroface transfer`."""


def add_arguments(parser):
    parser.add_argument('-o', '--output', default='out/demo', help='output folder (default: out/demo)')
    parser.add_argument('--max-frames', type=int, default=None, help='stop after this many frames')


def run(args):
    import argparse
    from neuroface.assets import asset_path
    from neuroface_system.commands import transfer
    video = asset_path('WolfgangLanger_Pexels.mp4')
    print(f'demo: transferring {video.name} into {args.output}/')
    # through transfer's own parser, so that every transfer option has its default here too
    parser = argparse.ArgumentParser()
    transfer.add_arguments(parser)
    options = [str(video), '-o', args.output]
    if args.max_frames is not None:
        options += ['--max-frames', str(args.max_frames)]
    return transfer.run(parser.parse_args(options))
