#!/usr/bin/env bash
# DDS Security for a run (opt-in): a certificate authority, an identity per participant,
# and the governance and permissions documents signed by the CA, all made with openssl.
#
#   scripts/security.sh DIR [NAME ...]     (default names: coordinator worker monitor)
#
# Writes into DIR (made if missing; an existing CA there is reused, so identities can be
# added later):
#   ca.pem, ca.key            the CA, for identities and for the documents (keep ca.key safe)
#   governance.p7s            every cgnp_* topic: authenticated, access-controlled, encrypted;
#                             no unauthenticated participant may join
#   permissions.p7s           what each identity may do, by its name's role:
#                               coordinator*  publish and subscribe every cgnp_* topic
#                               worker*       read run definitions and tasks, write results
#                                             and worker status
#                               monitor*      read progress, worker status, run definitions
#                               anything else join, read worker status, nothing more
#                             (DDS Security knows domains 0-230 only: secured runs use those)
#   NAME.pem, NAME.key        the identity (CN=NAME)
#   NAME.xml                  the Cyclone DDS config fragment that makes a participant NAME
#
# Use a fragment after the network config, in CYCLONEDDS_URI (Cyclone merges the list):
#   CYCLONEDDS_URI="file://$PWD/configs/dds/loopback.xml,file://DIR/worker.xml" cgnp-worker serve
# Adding a name rewrites permissions.p7s: give every participant the new copy.
set -euo pipefail
[ $# -ge 1 ] || { sed -n '2,25p' "$0" >&2; exit 2; }
dir=$1; shift
names=("$@")
[ ${#names[@]} -gt 0 ] || names=(coordinator worker monitor)
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
plugins=$(dirname "$(find /usr/lib /usr/local/lib -name 'libdds_security_auth.so*' 2>/dev/null | head -1)")
[ -f "$plugins/libdds_security_auth.so" ] || { echo "security.sh: Cyclone's security plugins (libdds_security_auth.so) not found" >&2; exit 1; }
quiet() { "$@" > /dev/null 2>&1 || { echo "security.sh: failed: $*" >&2; exit 1; }; }

if [ ! -f "$dir/ca.pem" ]; then
  quiet openssl req -x509 -newkey rsa:2048 -nodes -keyout "$dir/ca.key" -out "$dir/ca.pem" -days 3650 \
    -subj "/O=CGNP trainer/CN=CGNP CA $(basename "$dir")"
fi

# Topic patterns such as cgnp_* are words here, never file names: no globbing.
topics() { local t; set -f; for t in $1; do printf '            <topic>%s</topic>\n' "$t"; done; set +f; }
rule() {  # rule "publish topics" "subscribe topics"
  local publish=$1 subscribe=$2
  printf '      <allow_rule>\n        <domains><id_range><min>0</min><max>230</max></id_range></domains>\n'
  [ -z "$publish" ] || printf '        <publish>\n          <topics>\n%s\n          </topics>\n          <partitions><partition>*</partition></partitions>\n        </publish>\n' "$(topics "$publish")"
  [ -z "$subscribe" ] || printf '        <subscribe>\n          <topics>\n%s\n          </topics>\n          <partitions><partition>*</partition></partitions>\n        </subscribe>\n' "$(topics "$subscribe")"
  printf '      </allow_rule>\n'
}
grant() {  # grant NAME
  local name=$1 publish subscribe
  case "$name" in
    coordinator*) publish="cgnp_*"; subscribe="cgnp_*" ;;
    worker*) publish="cgnp_results cgnp_worker_status"; subscribe="cgnp_run_definition cgnp_tasks" ;;
    monitor*) publish=""; subscribe="cgnp_progress cgnp_worker_status cgnp_run_definition" ;;
    *) publish=""; subscribe="cgnp_worker_status" ;;
  esac
  printf '    <grant name="%s">\n      <subject_name>CN=%s,O=CGNP trainer</subject_name>\n' "$name" "$name"
  printf '      <validity><not_before>2020-01-01T00:00:00</not_before><not_after>2100-01-01T00:00:00</not_after></validity>\n'
  rule "$publish" "$subscribe"
  printf '      <default>DENY</default>\n    </grant>\n'
}

for name in "${names[@]}"; do
  case "$name" in *[!A-Za-z0-9_-]*|"") echo "security.sh: '$name': names are letters, digits, - and _" >&2; exit 2 ;; esac
  if [ ! -f "$dir/$name.pem" ]; then
    quiet openssl req -new -newkey rsa:2048 -nodes -keyout "$dir/$name.key" -out "$dir/$name.csr" -subj "/O=CGNP trainer/CN=$name"
    quiet openssl x509 -req -in "$dir/$name.csr" -CA "$dir/ca.pem" -CAkey "$dir/ca.key" -CAcreateserial -days 3650 -out "$dir/$name.pem"
    rm -f "$dir/$name.csr"
  fi
  cat > "$dir/$name.xml.tmp" <<EOF
<CycloneDDS>
  <Domain id="any">
    <Security>
      <Authentication>
        <Library initFunction="init_authentication" finalizeFunction="finalize_authentication" path="$plugins/libdds_security_auth.so"/>
        <IdentityCA>file:$dir/ca.pem</IdentityCA>
        <IdentityCertificate>file:$dir/$name.pem</IdentityCertificate>
        <PrivateKey>file:$dir/$name.key</PrivateKey>
      </Authentication>
      <Cryptographic>
        <Library initFunction="init_crypto" finalizeFunction="finalize_crypto" path="$plugins/libdds_security_crypto.so"/>
      </Cryptographic>
      <AccessControl>
        <Library initFunction="init_access_control" finalizeFunction="finalize_access_control" path="$plugins/libdds_security_ac.so"/>
        <PermissionsCA>file:$dir/ca.pem</PermissionsCA>
        <Governance>file:$dir/governance.p7s</Governance>
        <Permissions>file:$dir/permissions.p7s</Permissions>
      </AccessControl>
    </Security>
  </Domain>
</CycloneDDS>
EOF
  mv "$dir/$name.xml.tmp" "$dir/$name.xml"
done

# Every identity ever made in DIR gets its grant (the .pem files but the CA's).
granted=()
for pem in "$dir"/*.pem; do [ "$(basename "$pem")" = ca.pem ] || granted+=("$(basename "$pem" .pem)"); done
{
  printf '<?xml version="1.0" encoding="utf-8"?>\n<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">\n  <permissions>\n'
  for name in "${granted[@]}"; do grant "$name"; done
  printf '  </permissions>\n</dds>\n'
} > "$dir/permissions.xml"
cat > "$dir/governance.xml" <<'EOF'
<?xml version="1.0" encoding="utf-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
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
for doc in governance permissions; do
  quiet openssl smime -sign -in "$dir/$doc.xml" -text -out "$dir/$doc.p7s.tmp" -signer "$dir/ca.pem" -inkey "$dir/ca.key"
  mv "$dir/$doc.p7s.tmp" "$dir/$doc.p7s"
done
echo "security.sh: $dir: CA, governance, permissions for ${granted[*]}"
