from setuptools import find_packages, setup

package_name = 'uam_clik'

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
    description='Closed-loop inverse kinematics for the aerial manipulator and its rclpy node.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'state_listener = uam_clik.nodes.state_listener:main',
            'clik = uam_clik.nodes.clik_node:main',
        ],
    },
)
