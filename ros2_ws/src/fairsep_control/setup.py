"""Build script of the fairsep_control ament_python package."""

from setuptools import find_packages, setup

package_name = "fairsep_control"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
    ],
    package_data={package_name: ["data/*.yaml", "data/*/*.yaml"]},
    install_requires=["setuptools"],
    extras_require={"test": ["pytest"]},
    zip_safe=True,
    maintainer="fairsep developers",
    maintainer_email="fairsep@example.com",
    description="fairsep controller: LMI synthesis, certificates, switching controller node.",
    license="Apache-2.0",
    entry_points={
        "console_scripts": [
            "controller = fairsep_control.controller_node:main",
            "synthesize = fairsep_control.synthesize_cli:main",
        ]
    },
)
