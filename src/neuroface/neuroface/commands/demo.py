"""Run the main job on the default input: a real face video from the py-feat wheel."""


def add_arguments(parser):
    parser.add_argument('-o', '--output', default='out/demo', help='output folder (default: out/demo)')


def run(args):
    from pathlib import Path
    from neuroface.assets import asset_path
    from face_perception.extract_command import extract_rows
    from face_perception.openface_csv import write_openface_csv
    video = asset_path('WolfgangLanger_Pexels.mp4')
    out = Path(args.output)
    rows, results = extract_rows(str(video))
    write_openface_csv(out / 'source_aus.csv', rows)
    print(f'demo: {video.name}: {len(rows)} frames, face in {sum(r.success for r in results)}; '
          f'AUs in {out / "source_aus.csv"}')
