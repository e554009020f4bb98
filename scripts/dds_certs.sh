#!/usr/bin/env bash
# Generates a TEST DDS Security setup (DDS-Security 1.1 builtin plugins as Fast DDS implements them) into DIR:
#   identity_ca.pem / permissions_ca.pem   the ship's CA (one self-signed EC P-256 CA for both roles)
#   governance.xml / governance.p7s        domains 0-232: no unauthenticated participants, join / read / write
#                                          access control on every topic, discovery / liveliness / RTPS and
#                                          data encrypted (AES-GCM)
#   <name>/cert.pem, <name>/key.pem        identities signed by the CA
#   <name>/permissions.xml / .p7s          what each identity may publish / subscribe
# Identities:
#   engine    publishes and subscribes every topic (the navigation engine)
#   display   subscribes every topic, publishes nothing (a display, `shipnav echo`)
#   intruder  subscribes only: a valid identity WITHOUT publish permission
# and, signed by a different CA (not trusted by the ship):
#   rogue     a self-made identity + permissions granting everything (must be rejected)
#
# Usage: scripts/dds_certs.sh DIR [DAYS]        (DAYS of validity, default 3650)
# For a ship: keep ca.key offline, give every host only its own key, and re-sign permissions when roles change.
set -euo pipefail
if [ $# -lt 1 ]; then echo "usage: $0 DIR [DAYS]" >&2; exit 2; fi
DIR=$1
DAYS=${2:-3650}
command -v openssl >/dev/null || { echo "dds_certs.sh: openssl not found" >&2; exit 1; }
mkdir -p "$DIR"
cd "$DIR"
O="shipnav"
C="JP"
NOT_BEFORE=$(date -u -d '-1 day' +%Y-%m-%dT%H:%M:%S)
NOT_AFTER=$(date -u -d "+${DAYS} days" +%Y-%m-%dT%H:%M:%S)

make_ca() {  # $1 = file prefix, $2 = CN
  openssl ecparam -name prime256v1 -genkey -noout -out "$1.key" 2>/dev/null
  openssl req -new -x509 -sha256 -key "$1.key" -days "$DAYS" -subj "/C=$C/O=$O/CN=$2" -out "$1.pem" 2>/dev/null
}

make_identity() {  # $1 = name, $2 = CA prefix
  mkdir -p "$1"
  openssl ecparam -name prime256v1 -genkey -noout -out "$1/key.pem" 2>/dev/null
  openssl req -new -sha256 -key "$1/key.pem" -subj "/C=$C/O=$O/CN=$1" -out "$1/cert.csr" 2>/dev/null
  openssl x509 -req -sha256 -in "$1/cert.csr" -CA "$2.pem" -CAkey "$2.key" -CAcreateserial -days "$DAYS" \
    -out "$1/cert.pem" 2>/dev/null
  rm -f "$1/cert.csr"
  chmod 600 "$1/key.pem"
}

topics_xml() {  # $1 = "*" or "" (none)
  if [ -n "$1" ]; then printf '<topics><topic>%s</topic></topics>' "$1"; fi
}

make_permissions() {  # $1 = name, $2 = publish topic expr ("" = none), $3 = subscribe topic expr, $4 = CA prefix
  local pub sub
  pub=""; sub=""
  if [ -n "$2" ]; then pub="<publish>$(topics_xml "$2")</publish>"; fi
  if [ -n "$3" ]; then sub="<subscribe>$(topics_xml "$3")</subscribe>"; fi
  cat > "$1/permissions.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$1">
      <subject_name>CN=$1, O=$O, C=$C</subject_name>
      <validity>
        <not_before>$NOT_BEFORE</not_before>
        <not_after>$NOT_AFTER</not_after>
      </validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        $pub
        $sub
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
XML
  openssl smime -sign -in "$1/permissions.xml" -text -out "$1/permissions.p7s" -signer "$4.pem" -inkey "$4.key"
}

cat > governance.xml <<'XML'
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>232</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
XML

make_ca ca "shipnav test CA"
cp ca.pem identity_ca.pem
cp ca.pem permissions_ca.pem
openssl smime -sign -in governance.xml -text -out governance.p7s -signer ca.pem -inkey ca.key

make_identity engine ca
make_permissions engine "*" "*" ca
make_identity display ca
make_permissions display "" "*" ca
make_identity intruder ca
make_permissions intruder "" "*" ca

# An outsider with its own CA: a self-signed identity and permissions that grant everything.
make_ca rogue_ca "rogue CA"
make_identity rogue rogue_ca
make_permissions rogue "*" "*" rogue_ca

echo "dds_certs.sh: wrote CA, governance and identities engine, display, intruder, rogue to $DIR"
