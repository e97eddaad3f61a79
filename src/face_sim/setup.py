from setuptools import find_packages, setup

package_name = 'face_sim'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    package_data={package_name: ['data/*.npz']},
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='neuroface maintainers',
    maintainer_email='neuroface@example.org',
    description='Muscle-driven layered-skin face model, jaw and eyes, and its offscreen renderer.',
    license='Apache-2.0',
)
