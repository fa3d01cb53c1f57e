"""Build script of the fairsep_bringup ament_python package."""

from setuptools import find_packages, setup

package_name = "fairsep_bringup"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
    ],
    package_data={package_name: []},
    install_requires=["setuptools"],
    extras_require={"test": ["pytest"]},
    zip_safe=True,
    maintainer="fairsep developers",
    maintainer_email="fairsep@example.com",
    description="fairsep orchestration: scenario runs, recorder, bag recovery, replay.",
    license="Apache-2.0",
    entry_points={
        "console_scripts": [
            "flight = fairsep_bringup.composed_flight:main",
            "recorder = fairsep_bringup.recorder_node:main",
            "recover-bag = fairsep_bringup.recover_bag:main",
            "replay = fairsep_bringup.replay_node:main",
            "scenario = fairsep_bringup.scenario_cli:main",
        ]
    },
)
