schema_version: 1
output:
  directory: "shipnav-out"
  nav_csv: true
  nav_csv_interval_s: 1
  kml: true
  gpx: true
  track_interval_s: 1
  nmea:
    log: true
    log_file: "nav.nmea"
    udp:
      enabled: false
      host: "127.0.0.1"
      port: 10111
      format: plain
      source_id: "IN0001"
    rates:
      gga_hz: 1
      rmc_hz: 1
      vtg_hz: 1
      zda_hz: 1
      hdt_hz: 10
      ths_hz: 10
      rot_hz: 10
      pashr_hz: 10
