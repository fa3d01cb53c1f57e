"""Build script of the fairsep_sim ament_python package."""

from setuptools import find_packages, setup

package_name = "fairsep_sim"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
    ],
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="fairsep developers",
    maintainer_email="fairsep@example.com",
    description="Simulator side of fairsep: switched linear plant, nonlinear longitudinal hypersonic model, fairing-separation sequence and disturbance, simulator/recorder/replay nodes.",
    license="Apache-2.0",
    entry_points={"console_scripts": []},
)
