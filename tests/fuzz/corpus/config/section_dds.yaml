schema_version: 1
dds:
  enabled: false
  domain_id: 0
  transport: shm
  interfaces: "127.0.0.1"
  initial_peers: "127.0.0.1"
  discovery_server: "127.0.0.1:11811"
  participant_name: "shipnav"
  map_frame: "map"
  body_frame: "base_link"
  gnss_frame: "gnss"
  shipnav_topics: true
  ros2_topics: true
  queue_depth: 64
  nav_state:
    enabled: true
    name: "shipnav/nav_state"
    max_rate_hz: 0
    reliability: reliable
    durability: volatile
    history_depth: 10
    deadline_ms: 0
  init_report:
    enabled: true
    name: "shipnav/init_report"
    max_rate_hz: 0
    reliability: reliable
    durability: transient_local
    history_depth: 1
    deadline_ms: 0
  health:
    enabled: true
    name: "shipnav/health"
    max_rate_hz: 1
    reliability: reliable
    durability: volatile
    history_depth: 10
    deadline_ms: 0
  navsatfix:
    enabled: true
    name: "rt/shipnav/fix"
    max_rate_hz: 10
    reliability: reliable
    durability: volatile
    history_depth: 10
    deadline_ms: 0
  imu:
    enabled: true
    name: "rt/shipnav/imu"
    max_rate_hz: 0
    reliability: reliable
    durability: volatile
    history_depth: 10
    deadline_ms: 0
  odometry:
    enabled: true
    name: "rt/shipnav/odom"
    max_rate_hz: 0
    reliability: reliable
    durability: volatile
    history_depth: 10
    deadline_ms: 0
  security:
    enabled: false
    identity_ca: ""
    permissions_ca: ""
    identity_cert: ""
    private_key: ""
    governance: ""
    permissions: ""
