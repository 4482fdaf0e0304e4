import os
from pathlib import Path

from setuptools import find_packages, setup

package_name = 'uam_bringup'
HERE = Path(__file__).resolve().parent
CONFIG = HERE.parent.parent / 'config'    # the checkout's config/: scenarios, campaigns, layouts, profiles


def config_files() -> list[tuple[str, list[str]]]:
    """config/ into share/uam_bringup/config/, folder by folder (data_files copies files, not
    trees), as paths relative to this file, which is where colcon runs it from."""
    files = sorted(path for path in CONFIG.rglob('*') if path.is_file())
    folders: dict[str, list[str]] = {}
    for path in files:
        target = Path('share', package_name, 'config', path.parent.relative_to(CONFIG))
        folders.setdefault(os.path.normpath(target), []).append(os.path.relpath(path, HERE))
    return sorted(folders.items())


setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        *config_files(),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='uam-sim maintainers',
    maintainer_email='uam-sim@example.org',
    description='Scenarios, the in-process runner, the graph launcher, scoring and the uam command.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'uam = uam_bringup.cli.main:main',
            'container = uam_bringup.running.container:main',
        ],
    },
)
