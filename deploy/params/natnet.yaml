# NatNet ingest (swiftlet_natnet): Optitrack Motive's frames over UDP -> mocap/pose in NED.
# Every key with its default; docs/natnet.md maps them onto Motive's streaming settings.

loop_rate_hz: 1000            # Hz, node loop: polls the data and command sockets (never blocks)

natnet:
  connection: multicast       # Motive "Transmission Type": multicast or unicast
  server_address: 127.0.0.1   # IPv4 address of the Motive host ("Local Interface" in Motive's streaming pane)
  multicast_group: 239.255.42.99  # Motive "Multicast Interface" (connection: multicast)
  local_address: 0.0.0.0      # IPv4 address of this host's interface towards Motive; 0.0.0.0: the default one
  command_port: 1510          # -, Motive "Command Port"
  data_port: 1511             # -, Motive "Data Port"
  rigid_body_id: 1            # -, the vehicle's rigid body "Streaming ID" in Motive
  version: from-server        # NatNet version of the frames: from-server (connect handshake), 3.0, 3.1, 4.0, 4.1
  connect_retry_s: 1.0        # s, connect requests repeat until the server answers
  keep_alive_s: 1.0           # s, keep-alive period in unicast
  server_clock: own           # own (Motive's clock) or system (ticks are this host's system clock in ns: the mock server)
