#!/usr/bin/env bash
# A throw-away DDS Security setup for tests and trials (never for production keys): one CA that
# signs the identities and the governance and permissions documents, identities `tracker`,
# `argusd` and `observer` under it, an `intruder` whose certificate comes from another CA, and
# one Cyclone DDS configuration fragment per identity (OUTDIR/<identity>.xml) that loads
# Cyclone's security plugins (Debian's libddsc0debian) with them.
#
#   deploy/security/make-test-pki.sh OUTDIR
#   CYCLONEDDS_URI="file://$PWD/deploy/cyclonedds-loopback.xml,file://OUTDIR/argusd.xml" argusd ...
#
# What the permissions say (deploy/security/permissions.xml.in): only `tracker` may publish
# OrbitState and ElementSet, only `argusd` may publish ManeuverReport and TrackEvent; `argusd`
# reads the OD topics, `tracker` and `observer` read reports and events. The governance
# (governance.xml) refuses unauthenticated participants, checks read and write access on every
# topic and encrypts discovery and data.
set -euo pipefail
out=${1:?usage: make-test-pki.sh OUTDIR}
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"
out=$(cd "$out" && pwd)
cd "$out"

plugin_dir=$(dirname "$(dpkg -L libddsc0debian | grep '/libdds_security_auth\.so$' | head -1)")
[ -f "$plugin_dir/libdds_security_auth.so" ] || {
  echo "make-test-pki.sh: Cyclone's security plugins (libddsc0debian) are not installed" >&2
  exit 1
}

# new_ca NAME SUBJECT: a self-signed EC (prime256v1) CA, 10 years.
new_ca() {
  openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -sha256 \
    -keyout "$1_key.pem" -out "$1.pem" -days 3650 -subj "$2" 2> /dev/null
}
# new_identity NAME CA: a key and a certificate signed by CA, subject CN=NAME.
new_identity() {
  openssl req -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -sha256 \
    -keyout "$1_key.pem" -out "$1.csr" -subj "/C=NL/O=Argus Test/CN=$1" 2> /dev/null
  openssl x509 -req -in "$1.csr" -CA "$2.pem" -CAkey "$2_key.pem" -CAcreateserial -sha256 \
    -days 3650 -out "$1.pem" 2> /dev/null
  rm -f "$1.csr"
}

new_ca ca "/C=NL/O=Argus Test/CN=Argus Test CA"
new_ca rogue_ca "/C=NL/O=Somebody Else/CN=Rogue CA"
for identity in tracker argusd observer; do new_identity "$identity" ca; done
new_identity intruder rogue_ca

# sign IN OUT CA: the S/MIME signature DDS Security 1.1 (sec. 9.4.1.3) wants on the documents.
sign() {
  openssl smime -sign -in "$1" -text -out "$2" -signer "$3.pem" -inkey "$3_key.pem"
}
validity="s/@NOT_BEFORE@/$(date -u -d '-1 day' +%Y-%m-%dT%H:%M:%S)/;
  s/@NOT_AFTER@/$(date -u -d '+10 years' +%Y-%m-%dT%H:%M:%S)/"
cp "$here/governance.xml" governance.xml
sign governance.xml governance.p7s ca
sed "$validity" "$here/permissions.xml.in" > permissions.xml
sign permissions.xml permissions.p7s ca
# The intruder has a whole PKI of its own (so its participant starts), which argusd's CA does
# not trust; its own permissions let it do anything.
sign governance.xml rogue_governance.p7s rogue_ca
sed "$validity" "$here/rogue-permissions.xml.in" > rogue_permissions.xml
sign rogue_permissions.xml rogue_permissions.p7s rogue_ca

for identity in tracker argusd observer intruder; do
  ca=ca governance=governance permissions=permissions
  if [ "$identity" = intruder ]; then
    ca=rogue_ca governance=rogue_governance permissions=rogue_permissions
  fi
  cat > "$identity.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <Security>
      <Authentication>
        <Library path="$plugin_dir/libdds_security_auth.so" initFunction="init_authentication"
                 finalizeFunction="finalize_authentication"/>
        <IdentityCA>file:$out/$ca.pem</IdentityCA>
        <IdentityCertificate>file:$out/$identity.pem</IdentityCertificate>
        <PrivateKey>file:$out/${identity}_key.pem</PrivateKey>
      </Authentication>
      <AccessControl>
        <Library path="$plugin_dir/libdds_security_ac.so" initFunction="init_access_control"
                 finalizeFunction="finalize_access_control"/>
        <PermissionsCA>file:$out/$ca.pem</PermissionsCA>
        <Governance>file:$out/$governance.p7s</Governance>
        <Permissions>file:$out/$permissions.p7s</Permissions>
      </AccessControl>
      <Cryptographic>
        <Library path="$plugin_dir/libdds_security_crypto.so" initFunction="init_crypto"
                 finalizeFunction="finalize_crypto"/>
      </Cryptographic>
    </Security>
  </Domain>
</CycloneDDS>
XML
done
echo "make-test-pki.sh: identities tracker, argusd, observer, intruder (rogue CA) in $out"
