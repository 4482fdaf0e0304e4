from setuptools import find_packages, setup

package_name = 'uam_sim'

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
    description='Plant of the aerial manipulator: dynamics, disturbances, sensors, PID hover, and their rclpy nodes.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'state_talker = uam_sim.nodes.state_talker:main',
            'plant = uam_sim.nodes.plant_node:main',
            'sensor = uam_sim.nodes.sensor_node:main',
            'pid_hover = uam_sim.nodes.pid_hover_node:main',
            'recorder = uam_sim.nodes.recorder_node:main',
            'standard_topics = uam_sim.nodes.standard_topics_node:main',
        ],
    },
)
