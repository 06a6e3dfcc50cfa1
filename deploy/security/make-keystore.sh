#!/bin/sh
# make-keystore.sh: a DDS Security keystore for curvetrack (Fast DDS' built-in plugins: PKI-DH
# authentication, Access-Permissions, AES-GCM-GMAC), made with openssl.
#
#   deploy/security/make-keystore.sh [--vehicles /uav1,/uav2] [--days N] [--table FILE] KEYSTORE
#
# KEYSTORE (must not exist yet, or be empty) gets, in a layout like that of ROS 2's SROS2 keystores:
#   public/identity_ca.cert.pem     the identity CA: signs every participant's certificate
#   public/permissions_ca.cert.pem  the permissions CA: signs governance and permissions documents
#   public/governance.xml, .p7s     the domain's rules (below), signed as S/MIME
#   private/*_ca.key.pem            the two CA keys: keep them off the vehicles
#   enclaves/<enclave>/cert.pem, key.pem                one identity per service (CN=<enclave>)
#   enclaves/<enclave>/permissions.xml, permissions.p7s what it may publish and subscribe to
# The enclaves and their topics come from deploy/security/permissions.txt (--table), for each
# vehicle namespace of --vehicles (default /uav1): e.g. /uav1/controller, /learner, /recorder.
# A service uses its enclave with `--security KEYSTORE` (its fully qualified node name, or
# `--enclave NAME`).
#
# Governance, for every domain: unauthenticated participants are refused, joining needs valid
# permissions, discovery and liveliness are encrypted, RTPS messages signed, and every topic's
# data and metadata encrypted, with read and write access control.
#
# Exit 0 when made; 2 on a bad argument or table line; 1 when openssl fails.
set -eu

here=$(cd "$(dirname "$0")" && pwd)
vehicles=/uav1
days=3650
table=$here/permissions.txt
keystore=

usage() {
  echo "usage: make-keystore.sh [--vehicles /uav1,/uav2] [--days N] [--table FILE] KEYSTORE" >&2
  exit 2
}
fail() {
  echo "make-keystore.sh: $*" >&2
  exit 2
}

while [ $# -gt 0 ]; do
  case $1 in
    --vehicles) [ $# -ge 2 ] || usage; vehicles=$2; shift 2 ;;
    --days) [ $# -ge 2 ] || usage; days=$2; shift 2 ;;
    --table) [ $# -ge 2 ] || usage; table=$2; shift 2 ;;
    -h|--help) sed -n '2,23p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "make-keystore.sh: unknown option '$1'" >&2; usage ;;
    *) [ -z "$keystore" ] || usage; keystore=$1; shift ;;
  esac
done
[ -n "$keystore" ] || usage
command -v openssl >/dev/null 2>&1 || { echo "make-keystore.sh: openssl is not installed" >&2; exit 1; }
case $days in ''|*[!0-9]*) fail "--days: '$days' is not a whole number of days" ;; esac
[ -r "$table" ] || fail "$table: permissions table not found or not readable"
for v in $(echo "$vehicles" | tr ',' ' '); do
  echo "$v" | grep -Eq '^(/[A-Za-z][A-Za-z0-9_]*)+$' || fail "--vehicles: '$v' is not an absolute ROS 2 namespace"
done
if [ -e "$keystore" ] && [ -n "$(ls -A "$keystore" 2>/dev/null)" ]; then
  fail "$keystore: exists and is not empty (a keystore is made once; remove it first)"
fi

# One line per (enclave, allow, DDS topic), vehicles expanded; a bad line names the table's line.
rules=$(awk -v vehicles="$vehicles" -v table="$table" '
  BEGIN { n = split(vehicles, ns, ",") }
  /^[ \t]*(#|$)/ { next }
  {
    if ((NF != 3 && NF != 4) || ($2 != "publish" && $2 != "subscribe") || ($1 !~ /^(NS)?\// ) || ($3 !~ /^(NS)?\//)) {
      printf "%s:%d: expected ENCLAVE publish|subscribe TOPIC [PARAMETER], got: %s\n", table, NR, $0 > "/dev/stderr"
      bad = 1; exit 2
    }
    for (i = 1; i <= n; ++i) {
      e = $1; t = $3
      sub(/^NS/, ns[i], e); sub(/^NS/, ns[i], t)
      line = e " " $2 " rt" t
      if (!(line in seen)) { seen[line] = 1; print line }
    }
  }' "$table") || fail "bad permissions table"

mkdir -p "$keystore/public" "$keystore/private" "$keystore/enclaves"
chmod 700 "$keystore/private"
pub=$keystore/public
priv=$keystore/private
log=$keystore/private/openssl.log
: >"$log"
run() {
  "$@" >>"$log" 2>&1 || { echo "make-keystore.sh: openssl failed: $*" >&2; cat "$log" >&2; exit 1; }
}

# The two CAs: self-signed, ECDSA P-256 (what PKI-DH accepts along with RSA-2048).
for ca in identity_ca permissions_ca; do
  run openssl ecparam -name prime256v1 -genkey -noout -out "$priv/$ca.key.pem"
  run openssl req -x509 -new -sha256 -key "$priv/$ca.key.pem" -days "$days" \
      -subj "/O=curvetrack/CN=curvetrack $(echo $ca | tr '_' ' ')" -out "$pub/$ca.cert.pem"
done

now=$(date -u -d "-1 day" +%Y-%m-%dT%H:%M:%S)  # a day back: hosts whose clocks differ a little
until=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)
sign() {  # S/MIME, clear-signed, as the DDS Security specification has the documents
  run openssl smime -sign -text -in "$1" -out "$2" -signer "$pub/permissions_ca.cert.pem" \
      -inkey "$priv/permissions_ca.key.pem"
}

cat >"$pub/governance.xml" <<'EOF'
<?xml version="1.0" encoding="UTF-8"?>
<!-- curvetrack's domain governance (deploy/security/make-keystore.sh). -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>232</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>SIGN</rtps_protection_kind>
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
EOF
sign "$pub/governance.xml" "$pub/governance.p7s"

count=0
for enclave in $(echo "$rules" | awk '{ print $1 }' | sort -u); do
  dir=$keystore/enclaves$enclave
  mkdir -p "$dir"
  # The CN is the enclave name; openssl's -subj needs its slashes escaped.
  run openssl ecparam -name prime256v1 -genkey -noout -out "$dir/key.pem"
  run openssl req -new -sha256 -key "$dir/key.pem" -subj "/CN=$(echo "$enclave" | sed 's|/|\\/|g')" \
      -out "$dir/cert.csr"
  run openssl x509 -req -sha256 -in "$dir/cert.csr" -CA "$pub/identity_ca.cert.pem" \
      -CAkey "$priv/identity_ca.key.pem" -set_serial "0x$(openssl rand -hex 16)" -days "$days" -out "$dir/cert.pem"
  rm -f "$dir/cert.csr"
  chmod 600 "$dir/key.pem"
  topics() {  # $1: publish or subscribe
    echo "$rules" | awk -v e="$enclave" -v a="$1" '$1 == e && $2 == a { printf "            <topic>%s</topic>\n", $3 }'
  }
  {
    echo '<?xml version="1.0" encoding="UTF-8"?>'
    echo "<!-- Permissions of enclave $enclave, from deploy/security/permissions.txt (make-keystore.sh). -->"
    echo '<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"'
    echo '     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">'
    echo '  <permissions>'
    echo "    <grant name=\"$enclave\">"
    echo "      <subject_name>CN=$enclave</subject_name>"
    echo "      <validity><not_before>$now</not_before><not_after>$until</not_after></validity>"
    echo '      <allow_rule>'
    echo '        <domains><id_range><min>0</min><max>232</max></id_range></domains>'
    if [ -n "$(topics publish)" ]; then
      echo '        <publish>'
      echo '          <topics>'
      topics publish
      echo '          </topics>'
      echo '        </publish>'
    fi
    if [ -n "$(topics subscribe)" ]; then
      echo '        <subscribe>'
      echo '          <topics>'
      topics subscribe
      echo '          </topics>'
      echo '        </subscribe>'
    fi
    echo '      </allow_rule>'
    echo '      <default>DENY</default>'
    echo '    </grant>'
    echo '  </permissions>'
    echo '</dds>'
  } >"$dir/permissions.xml"
  sign "$dir/permissions.xml" "$dir/permissions.p7s"
  count=$((count + 1))
done
rm -f "$log"
echo "make-keystore.sh: $keystore: $count enclaves ($(echo "$rules" | awk '{ print $1 }' | sort -u | tr '\n' ' ')), valid $days days"
