from setuptools import find_packages, setup

package_name = 'neck_controller'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
    ],
    package_data={package_name: ['data/*.npz']},
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='neuroface maintainers',
    maintainer_email='neuroface@example.org',
    description='Hill-type neck muscles with a 25 Hz voluntary and a 4 kHz reflex controller.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'voluntary_controller = neck_controller.nodes.voluntary_controller:main',
            'reflex_controller = neck_controller.nodes.reflex_controller:main',
        ],
    },
)
