"""Build script of the fairsep_sim ament_python package."""

from glob import glob

from setuptools import find_packages, setup

package_name = "fairsep_sim"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
        (
            "share/" + package_name + "/scenarios",
            sorted(glob(package_name + "/data/scenarios/*.yaml")),
        ),
    ],
    package_data={package_name: ["data/*.yaml", "data/*/*.yaml"]},
    install_requires=["setuptools"],
    extras_require={"test": ["pytest"]},
    zip_safe=True,
    maintainer="fairsep developers",
    maintainer_email="fairsep@example.com",
    description="fairsep simulator: flight physics, separation sequence, simulator nodes.",
    license="Apache-2.0",
    entry_points={
        "console_scripts": [
            "linearize = fairsep_sim.linearize_cli:main",
            "simulator = fairsep_sim.simulator_node:main",
        ]
    },
)
