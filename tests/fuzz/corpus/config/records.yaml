input:
  nmea_files:
    - {path: "gnss.nmea"}
    - {path: "\u00e9\x00", checksum: optional}
  udp: {enabled: true, port: 70000}
init:
  xy:
    enabled: true
    params: {a.b: 1, "bad key": 2}
