#!/bin/sh
# Makes the DDS Security files of a VR room (docs/deploy.md, "A secured room") with openssl:
# the room's certificate authority, one identity (key and certificate) per machine role, the
# signed governance (authenticated participants only, discovery, liveliness and data
# encrypted, reading and writing every vg/ topic access-controlled) and one signed permissions
# document per identity:
#
#   tracker   may write vg/pose6 vg/pose4 vg/cursor vg/trigger vg/screen vg/status vg/observation6
#   fusion    may read every vg/ topic, write vg/pose6 and vg/status
#   viewer    may read every vg/ topic, write nothing
#
#   dds-room-security.sh --out room/ --tracker tracker-a --tracker tracker-b --fusion fuse \
#       --viewer wall [--days 365]
#
# Then on each machine: scripts/dds-room-config.sh --security room/ --identity NAME ...
# A machine needs ca.pem, governance.p7s and its own NAME.pem, NAME.key, permissions-NAME.p7s;
# ca.key signs and must stay with whoever runs this script. An existing directory is refused
# unless --overwrite is given (a new CA invalidates every identity made before). Exit 2 for a
# bad command line, 1 when openssl fails.
set -eu

usage() {
  echo "usage: dds-room-security.sh --out DIR [--tracker NAME]... [--fusion NAME]..." \
    "[--viewer NAME]... [--days N] [--overwrite]" >&2
  exit 2
}

OUT=""
DAYS=365
OVERWRITE=0
ROLES=""  # "role:name role:name ..."
while [ $# -gt 0 ]; do
  case "$1" in
    --out) [ $# -ge 2 ] || usage; OUT=$2; shift 2 ;;
    --tracker|--fusion|--viewer)
      [ $# -ge 2 ] || usage
      echo "$2" | grep -Eq '^[A-Za-z0-9][A-Za-z0-9_-]{0,63}$' ||
        { echo "dds-room-security.sh: identity name '$2': letters, digits, '-' and '_', 1-64" >&2; exit 2; }
      case " $ROLES " in *":$2 "*)
        echo "dds-room-security.sh: identity '$2' given twice" >&2; exit 2 ;;
      esac
      ROLES="$ROLES ${1#--}:$2"; shift 2 ;;
    --days)
      [ $# -ge 2 ] || usage
      echo "$2" | grep -Eq '^[1-9][0-9]{0,4}$' ||
        { echo "dds-room-security.sh: --days must be 1..99999, got '$2'" >&2; exit 2; }
      DAYS=$2; shift 2 ;;
    --overwrite) OVERWRITE=1; shift ;;
    -h|--help) sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "dds-room-security.sh: unknown argument '$1'" >&2; usage ;;
  esac
done
[ -n "$OUT" ] || { echo "dds-room-security.sh: --out is required" >&2; usage; }
[ -n "$ROLES" ] || { echo "dds-room-security.sh: no identity (--tracker, --fusion, --viewer)" >&2; usage; }
if [ -e "$OUT/ca.pem" ] && [ "$OVERWRITE" -ne 1 ]; then
  echo "dds-room-security.sh: $OUT already holds a room (ca.pem); --overwrite replaces it" >&2
  exit 2
fi
mkdir -p "$OUT"
umask 077

ORG="Vision Graph room"
NOT_BEFORE=$(date -u +%Y-%m-%dT%H:%M:%S)
NOT_AFTER=$(date -u -d "+$DAYS days" +%Y-%m-%dT%H:%M:%S)
ALL_TOPICS="vg/pose6 vg/pose4 vg/cursor vg/trigger vg/screen vg/status vg/observation6"

ssl() { openssl "$@" 2>"$OUT/openssl.log" || { cat "$OUT/openssl.log" >&2; exit 1; }; }
sign() { ssl smime -sign -in "$1" -text -out "$2" -signer "$OUT/ca.pem" -inkey "$OUT/ca.key"; }
topics_xml() { for t in "$@"; do printf '              <topic>%s</topic>\n' "$t"; done; }

ssl ecparam -name prime256v1 -genkey -noout -out "$OUT/ca.key"
ssl req -x509 -new -key "$OUT/ca.key" -sha256 -days "$DAYS" -subj "/O=$ORG/CN=$ORG CA" \
  -out "$OUT/ca.pem"

cat >"$OUT/governance.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>230</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>vg/*</topic_expression>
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
EOF
sign "$OUT/governance.xml" "$OUT/governance.p7s"

for entry in $ROLES; do
  role=${entry%%:*}
  name=${entry#*:}
  ssl ecparam -name prime256v1 -genkey -noout -out "$OUT/$name.key"
  ssl req -new -key "$OUT/$name.key" -subj "/O=$ORG/CN=$name" -out "$OUT/$name.csr"
  ssl x509 -req -in "$OUT/$name.csr" -CA "$OUT/ca.pem" -CAkey "$OUT/ca.key" -CAcreateserial \
    -days "$DAYS" -sha256 -out "$OUT/$name.pem"
  rm -f "$OUT/$name.csr"
  case $role in
    tracker) publish=$ALL_TOPICS; subscribe="" ;;
    fusion) publish="vg/pose6 vg/status"; subscribe=$ALL_TOPICS ;;
    viewer) publish=""; subscribe=$ALL_TOPICS ;;
  esac
  {
    cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
  <permissions>
    <grant name="$role-$name">
      <subject_name>CN=$name,O=$ORG</subject_name>
      <validity><not_before>$NOT_BEFORE</not_before><not_after>$NOT_AFTER</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
EOF
    if [ -n "$publish" ]; then
      echo "        <publish><topics>"
      # shellcheck disable=SC2086
      topics_xml $publish
      echo "        </topics></publish>"
    fi
    if [ -n "$subscribe" ]; then
      echo "        <subscribe><topics>"
      # shellcheck disable=SC2086
      topics_xml $subscribe
      echo "        </topics></subscribe>"
    fi
    cat <<EOF
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  } >"$OUT/permissions-$name.xml"
  sign "$OUT/permissions-$name.xml" "$OUT/permissions-$name.p7s"
  echo "dds-room-security.sh: $role '$name': $OUT/$name.pem, $OUT/permissions-$name.p7s"
done
rm -f "$OUT/openssl.log" "$OUT/ca.srl"
chmod 644 "$OUT"/*.pem "$OUT"/*.p7s "$OUT"/*.xml
echo "dds-room-security.sh: room CA $OUT/ca.pem (keep $OUT/ca.key private)"
