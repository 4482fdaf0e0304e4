from setuptools import find_packages, setup

package_name = 'uam_gym'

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
    maintainer='uam-sim maintainers',
    maintainer_email='uam-sim@example.org',
    description='Gymnasium environments over the aerial manipulator plant.',
    license='Apache-2.0',
)
