"""The rosbag2/MCAP bag module: writing, reading, metadata, recovery, message definitions."""
