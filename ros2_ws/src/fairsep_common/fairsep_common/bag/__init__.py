"""The rosbag2/MCAP bag module (ROS-free).

``metadata`` (METADATA_FILE, the .mcap lookup, topics, QoS, metadata.yaml), ``definitions``
(ros2msg definitions and RIHS01 hashes via rosbags' typestore), ``writer`` (crash-safe writing),
``recovery`` (the salvage loop over a damaged .mcap, recover_bag), ``reader`` (a flight as
arrays), ``columns`` (the numpy column reader of raw CDR).
"""
