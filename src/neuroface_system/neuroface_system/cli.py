"""The `neuroface` command line: one program, one subcommand per offline job.

Each subcommand lives in a module exposing `add_arguments(parser)` and `run(args)`; modules import
their heavy dependencies inside `run`, so `neuroface --help` stays fast.
"""
import argparse
import importlib
import sys

# name -> (module, one-line help)
COMMANDS = {
    'bag': ('face_perception.bag_command', 'write a video into a rosbag2, record topics of a running graph, inspect a bag'),
    'demo': ('neuroface_system.commands.demo', 'run the main job on the default input (a real face video)'),
    'extract': ('face_perception.extract_command', 'extract AUs and head pose to an OpenFace-style CSV'),
    'fetch-assets': ('neuroface_system.commands.fetch_assets', 'download and sha256-check models and test media'),
    'generate': ('face_controller.generate_command', 'generate (AUs, activations) training pairs from the face model'),
    'graph': ('neuroface_system.commands.graph', 'run the ROS 2 node graph (one process or --processes) without a ROS install'),
    'neck-train': ('neck_controller.train_command',
                   "generate equilibrium data from the neck model and train the voluntary controller's network"),
    'transfer': ('neuroface_system.commands.transfer', 'transfer a face video/image/bag onto the model: side-by-side output'),
    'render': ('face_sim.render_command',
               'render the biomechanical face (activations, expression, muscle, or --sheet) to PNG'),
    'train': ('face_controller.train_command', 'train the FACS -> muscle network on a generated data set'),
    'evaluate': ('face_controller.evaluate_command', 'transfer error (source vs re-extracted AUs) on images/videos'),
}


def build_parser():
    parser = argparse.ArgumentParser(
        prog='neuroface',
        description='Transfer facial expressions and head movements onto a biomechanical face-head-neck model.')
    verbose_help = "show third-party libraries' start-up output (MediaPipe, TF Lite, protobuf warnings)"
    parser.add_argument('-v', '--verbose', action='store_true', help=verbose_help)
    # the same option after the subcommand (`neuroface demo --verbose`); SUPPRESS keeps the top-level value
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument('-v', '--verbose', action='store_true', default=argparse.SUPPRESS, help=verbose_help)
    sub = parser.add_subparsers(dest='command', metavar='COMMAND')
    for name, (module_name, help_text) in sorted(COMMANDS.items()):
        module = importlib.import_module(module_name)
        command_parser = sub.add_parser(name, help=help_text, description=(module.__doc__ or help_text).strip(),
                                        parents=[common])
        module.add_arguments(command_parser)
        command_parser.set_defaults(_module=module)
    return parser


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    from neuroface import quiet
    if args.verbose:
        quiet.set_verbose(True)   # inherited by graph nodes and Ray workers
    quiet.quiet_warnings()
    from neuroface import dds_profile
    dds_profile.use_project_profile()   # for the graph's nodes, bag record and transfer's own participants
    if args.command is None:
        parser.print_help()
        return 0
    try:
        return args._module.run(args) or 0
    except KeyboardInterrupt:
        print('neuroface: interrupted', file=sys.stderr)
        return 130
    except (FileNotFoundError, ValueError, RuntimeError) as error:
        print(f'neuroface {args.command}: error: {error}', file=sys.stderr)
        return 2


if __name__ == '__main__':
    sys.exit(main())
