from setuptools import find_packages, setup

package_name = 'face_perception'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='neuroface maintainers',
    maintainer_email='neuroface@example.org',
    description='Frame sources, AU and head-pose extraction from faces (MediaPipe FaceLandmarker).',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'video_source = face_perception.nodes.video_source:main',
            'au_extractor = face_perception.nodes.au_extractor:main',
            'bag_replay = face_perception.nodes.bag_replay:main',
            'openface_replay = face_perception.nodes.openface_replay:main',
        ],
    },
)
