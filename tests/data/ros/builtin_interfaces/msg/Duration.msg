# builtin_interfaces/msg/Duration (ROS 2)
# Duration defines a period between two time points.

# The seconds component, valid over all int32 values.
int32 sec

# The nanoseconds component, valid in the range [0, 1e9), to be added to the seconds component.
# e.g. the duration -1.7 seconds is represented as {sec: -2, nanosec: 3e8}
uint32 nanosec
