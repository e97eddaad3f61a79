"""The committed OpenFace readings (data/openface) and the media they were read from: every medium that
sources.yaml lists is a registered asset with the same member and sha256, its CSVs are there, agree
with each other and are OpenFace CSVs, and every calibration input has a subject. No media needed."""
import pytest
import yaml

from face_perception import calibrate
from face_perception.openface_csv import read_openface_csv
from neuroface.assets import ASSETS, Deb

SOURCES = yaml.safe_load((calibrate.DATA_DIR / 'sources.yaml').read_text())['media']


@pytest.mark.parametrize('entry', SOURCES, ids=[m['asset'] for m in SOURCES])
def test_each_medium_is_a_registered_asset_with_its_readings(entry):
    package, member, digest = ASSETS[entry['asset']]
    assert member == entry['member'] and digest == entry['sha256']
    separator = '=' if isinstance(package, Deb) else '=='          # apt-get download pkg=version; pip pkg==version
    assert package.requirement == f"{entry['package']}{separator}{entry['version']}"
    for key in ('licence', 'subject', 'kind', 'openface_modes'):
        assert entry[key], key
    expected = {f"{entry['asset']}.{mode}.csv" for mode in entry['openface_modes']} | \
        {f"{entry['asset']}.landmarks2d.csv"}
    assert set(entry['files']) == expected
    rows = {name: (calibrate.DATA_DIR / name).read_text().splitlines() for name in entry['files']}
    counts = {len(lines) for lines in rows.values()}
    assert len(counts) == 1, counts                          # the same frames in every file
    if entry['kind'] == 'still':
        assert counts == {2} and entry['openface_modes'] == ['static']
    static = read_openface_csv(calibrate.DATA_DIR / f"{entry['asset']}.static.csv")
    assert any(row['success'] for row in static)


def test_every_calibration_input_has_a_subject():
    assert set(calibrate.REFERENCE_SUBJECTS) == set(calibrate.STILLS) | set(calibrate.VIDEOS)
    inputs = calibrate.data_inputs()
    assert [i[0] for i in inputs] == [m['asset'] for m in SOURCES]
    for asset, csv_path, mode, subject in inputs:
        assert csv_path.is_file() and mode in ('image', 'video') and subject
    subjects = set(calibrate.REFERENCE_SUBJECTS.values()) | {i[3] for i in inputs}
    assert len(subjects) >= 23


def test_a_member_of_a_debian_package_is_read_from_its_data_tar(tmp_path):
    import io
    import tarfile
    from neuroface import assets
    payload = b'\xff\xd8 not really a jpeg'
    data = io.BytesIO()
    with tarfile.open(fileobj=data, mode='w:xz') as archive:
        info = tarfile.TarInfo('./usr/share/doc/pkg/examples/face.jpg')
        info.size = len(payload)
        archive.addfile(info, io.BytesIO(payload))
    members = [(b'debian-binary', b'2.0\n'), (b'control.tar.xz', b'x' * 5), (b'data.tar.xz', data.getvalue())]
    deb = tmp_path / 'pkg_1.0_all.deb'
    with open(deb, 'wb') as handle:
        handle.write(b'!<arch>\n')
        for name, body in members:          # ar headers: name 16, mtime 12, uid 6, gid 6, mode 8, size 10, magic
            handle.write(name.ljust(16) + b'0'.ljust(12) + b'0'.ljust(6) + b'0'.ljust(6) + b'100644'.ljust(8) +
                         str(len(body)).encode().ljust(10) + b'`\n' + body + (b'\n' if len(body) % 2 else b''))
    assert assets._read_member(deb, './usr/share/doc/pkg/examples/face.jpg') == payload
    with pytest.raises(KeyError):
        assets._read_member(deb, './usr/share/doc/pkg/examples/missing.jpg')
