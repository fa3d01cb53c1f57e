"""Build script of the fairsep_analysis ament_python package."""

from setuptools import find_packages, setup

package_name = "fairsep_analysis"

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
    description="fairsep flight analysis: metrics, decay bound, report, figures, command diff.",
    license="Apache-2.0",
    entry_points={
        "console_scripts": [
            "analyze = fairsep_analysis.analyze_entry:main",
        ]
    },
)
