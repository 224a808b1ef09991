#!/bin/sh
# Writes a Cyclone DDS configuration for one machine of a VR room (docs/deploy.md) on stdout:
# DDS on one network interface only, no multicast, unicast discovery of the listed peers (the
# other machines' addresses), the shipped configuration's lease and announcement period, and
# optionally DDS Security with this machine's identity from a room made by
# scripts/dds-room-security.sh.
#
#   dds-room-config.sh --address 10.0.0.5 --peer 10.0.0.6 --peer 10.0.0.7 > tracker.xml
#   dds-room-config.sh --address 10.0.0.5 --peer 10.0.0.6 --security room/ --identity tracker-a
#   CYCLONEDDS_URI=file://$PWD/tracker.xml vg-tracker ...
#
# Exit 2 with a message for a bad command line (a missing or malformed address, a security
# directory without the files of that identity).
set -eu

usage() {
  echo "usage: dds-room-config.sh --address IPV4 [--peer IPV4]... [--security DIR --identity NAME]" >&2
  exit 2
}
is_ipv4() {
  echo "$1" | grep -Eq '^([0-9]{1,3}\.){3}[0-9]{1,3}$' || return 1
  for part in $(echo "$1" | tr . ' '); do [ "$part" -le 255 ] || return 1; done
}

ADDRESS=""
PEERS=""
SECURITY=""
IDENTITY=""
while [ $# -gt 0 ]; do
  case "$1" in
    --address) [ $# -ge 2 ] || usage; ADDRESS=$2; shift 2 ;;
    --peer) [ $# -ge 2 ] || usage; PEERS="$PEERS $2"; shift 2 ;;
    --security) [ $# -ge 2 ] || usage; SECURITY=$2; shift 2 ;;
    --identity) [ $# -ge 2 ] || usage; IDENTITY=$2; shift 2 ;;
    -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "dds-room-config.sh: unknown argument '$1'" >&2; usage ;;
  esac
done
[ -n "$ADDRESS" ] || { echo "dds-room-config.sh: --address is required" >&2; usage; }
for a in $ADDRESS $PEERS; do
  is_ipv4 "$a" || { echo "dds-room-config.sh: '$a' is not an IPv4 address" >&2; exit 2; }
done
if [ -n "$SECURITY$IDENTITY" ]; then
  [ -n "$SECURITY" ] && [ -n "$IDENTITY" ] ||
    { echo "dds-room-config.sh: --security and --identity go together" >&2; exit 2; }
  SECURITY=$(cd "$SECURITY" 2>/dev/null && pwd) ||
    { echo "dds-room-config.sh: security directory not found" >&2; exit 2; }
  for f in ca.pem governance.p7s "$IDENTITY.pem" "$IDENTITY.key" "permissions-$IDENTITY.p7s"; do
    [ -r "$SECURITY/$f" ] ||
      { echo "dds-room-config.sh: $SECURITY/$f missing (made by dds-room-security.sh)" >&2; exit 2; }
  done
fi

cat <<EOF
<?xml version="1.0" encoding="UTF-8" ?>
<!-- Vision Graph room configuration for the machine at $ADDRESS (scripts/dds-room-config.sh,
     docs/deploy.md). Unicast discovery of the peers below, no multicast. A tracker machine also
     sets net.ipv4.neigh.<its interface>.unres_qlen_bytes = 16384, or a cut link stalls the
     tracker for up to 3 s (docs/deploy.md, "A tracker machine's neighbour queue"). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="$ADDRESS"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>64</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="$ADDRESS"/>
EOF
for p in $PEERS; do echo "        <Peer address=\"$p\"/>"; done
cat <<EOF
      </Peers>
      <LeaseDuration>1.5 s</LeaseDuration>
      <SPDPInterval>0.5 s</SPDPInterval>
    </Discovery>
    <Internal>
      <GenerateKeyhash>true</GenerateKeyhash>
    </Internal>
EOF
if [ -n "$SECURITY" ]; then
  # Debian installs the plugins beside libddsc, not on the loader's path.
  PLUGINS=${VG_DDS_SECURITY_PLUGINS:-/usr/lib/x86_64-linux-gnu/libddsc0debian}
  cat <<EOF
    <Security>
      <Authentication>
        <Library path="$PLUGINS/libdds_security_auth.so" initFunction="init_authentication" finalizeFunction="finalize_authentication"/>
        <IdentityCA>file:$SECURITY/ca.pem</IdentityCA>
        <IdentityCertificate>file:$SECURITY/$IDENTITY.pem</IdentityCertificate>
        <PrivateKey>file:$SECURITY/$IDENTITY.key</PrivateKey>
      </Authentication>
      <AccessControl>
        <Library path="$PLUGINS/libdds_security_ac.so" initFunction="init_access_control" finalizeFunction="finalize_access_control"/>
        <PermissionsCA>file:$SECURITY/ca.pem</PermissionsCA>
        <Governance>file:$SECURITY/governance.p7s</Governance>
        <Permissions>file:$SECURITY/permissions-$IDENTITY.p7s</Permissions>
      </AccessControl>
      <Cryptographic>
        <Library path="$PLUGINS/libdds_security_crypto.so" initFunction="init_crypto" finalizeFunction="finalize_crypto"/>
      </Cryptographic>
    </Security>
EOF
fi
cat <<EOF
    <Tracing>
      <Verbosity>warning</Verbosity>
      <OutputFile>stderr</OutputFile>
    </Tracing>
  </Domain>
</CycloneDDS>
EOF
