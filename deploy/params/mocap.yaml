# Mocap process (swiftlet_mocap): an Optitrack-like source over WiFi. Every key with its default.
# Optitrack axes (converted to NED in one place, components/natnet/optitrack_frame.hpp):
#   world X = north, Y = up, Z = east; rigid body X = forward, Y = up, Z = right.

loop_rate_hz: 1000            # Hz, node loop: feeds new sim/truth, publishes samples whose delivery time has come
output: dds                   # dds: publish mocap/pose; natnet: a mock Motive server sending NatNet frames (docs/natnet.md)

mocap:
  rate_hz: 120                # Hz, camera sample rate on a fixed grid from the first truth sample (10 for degraded runs)
  rigid_body_id: 1            # -, rigid-body id published in mocap/pose
  position_noise_m: 0.001     # m, white-noise std per axis (applied in Optitrack axes)
  heading_noise_rad: 0.002    # rad, white-noise std of the heading (rotation about Optitrack's up axis)
  latency_s: 0.010            # s, fixed delay from sample time to delivery (processing + WiFi)
  jitter_s: 0.002             # s, extra delay, uniform in [0, jitter_s]; delivery never reorders
  dropout_probability: 0.0    # -, each sample independently lost on the link
  outages: ""                 # tracking outages "start_s:length_s, ..." in s after the first truth sample, e.g. "5.0:0.8"
  outage_mode: untracked      # during an outage: untracked (tracked=false, NaN pose) or silent (nothing sent)
  seed: 1                     # -, seed of noise, jitter and dropout (the scenario sets it)

natnet:                       # the mock Motive server (output: natnet, real time only)
  destination: 127.0.0.1      # IPv4 address the frames go to: the ingest's host, or a multicast group (239.255.42.99)
  data_port: 1511             # -, UDP port the frames go to (the ingest's natnet.data_port)
  command_port: 1510          # -, UDP port that answers connect requests (the ingest's natnet.command_port)
  local_address: 0.0.0.0      # IPv4 address the command port binds to; 0.0.0.0: every interface
  version: "4.1"              # NatNet version of the frames and the server info: 3.0, 3.1, 4.0, 4.1
  multicast_ttl: 1            # -, hops of multicast frames
