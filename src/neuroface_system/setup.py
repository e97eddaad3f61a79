from setuptools import find_packages, setup

package_name = 'neuroface_system'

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
    description='The whole head composed (face, neck, renderer; the simulator node) and the neuroface command line.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'neuroface = neuroface_system.cli:main',
            'simulator = neuroface_system.nodes.simulator:main',
        ],
    },
)
