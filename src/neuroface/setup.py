from setuptools import find_packages, setup

package_name = 'neuroface'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
    ],
    install_requires=['setuptools'],
    python_requires='>=3.11',
    zip_safe=True,
    maintainer='neuroface maintainers',
    maintainer_email='neuroface@example.org',
    description='The ground of the house: paths, assets, ROS message conversion, node start and stop, the node registry.',
    license='Apache-2.0',
)
