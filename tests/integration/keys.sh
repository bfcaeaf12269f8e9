#!/usr/bin/env bash
# `swiftlet keys create` and the refusal of bad credentials at start: the keystore's layout,
# `openssl verify` of every certificate, ECDSA P-256 keys, the signed documents, no overwrite;
# then a component (the mocap) and a tool (param) started with an expired, a foreign-CA, a wrongly
# signed certificate or a missing file, each refused with exit code 2 and the file named.
# usage: keys.sh SWIFTLET_CLI BIN_DIR OUT_DIR DOMAIN
set -uo pipefail
cli="$1"; bin="$2"; out="$3"; domain="$4"
source "$(dirname "$0")/checks.sh"
rm -rf "$out"; mkdir -p "$out"
ks="$out/ks"

check "keys create exits 0" "$cli" keys create "$ks" --days 30
check "the CA's certificate and key" test -f "$ks/public/ca.cert.pem" -a -f "$ks/private/ca.key.pem"
check "the CA's key is private" test "$(stat -c %a "$ks/private/ca.key.pem")" = 600
check "the signed governance" openssl smime -verify -in "$ks/enclaves/governance.p7s" -CAfile "$ks/public/ca.cert.pem" -out /dev/null
enclaves="plant mocap estimator guidance attitude recorder launcher operator"
check "one enclave per process of the rectangle, the launcher and the operator" \
  test "$(ls "$ks/enclaves" | grep -v governance | sort | tr '\n' ' ')" = "$(echo $enclaves | tr ' ' '\n' | sort | tr '\n' ' ')"
for e in $enclaves; do
  d="$ks/enclaves/$e"
  check "$e: cert.pem key.pem permissions.p7s" test -f "$d/cert.pem" -a -f "$d/key.pem" -a -f "$d/permissions.p7s"
  check "$e: openssl verify" openssl verify -CAfile "$ks/public/ca.cert.pem" "$d/cert.pem"
  check "$e: subject CN=$e" grep -q "CN *= *$e\$" <(openssl x509 -in "$d/cert.pem" -noout -subject)
  check "$e: ECDSA P-256" grep -q "NIST CURVE: P-256" <(openssl pkey -in "$d/key.pem" -noout -text)
  check "$e: valid 30 days" openssl x509 -in "$d/cert.pem" -noout -checkend $((29 * 86400))
  check "$e: not valid 31 days" bash -c "! openssl x509 -in '$d/cert.pem' -noout -checkend $((31 * 86400)) > /dev/null"
  check "$e: permissions signed" openssl smime -verify -in "$d/permissions.p7s" -CAfile "$ks/public/ca.cert.pem" -out /dev/null
done
check "mocap may not publish attitude/motor_command" bash -c "! grep -q attitude/motor_command <(sed -n '/<publish>/,/<\/publish>/p' '$ks/enclaves/mocap/permissions.xml')"
"$cli" keys create "$ks" > /dev/null 2> "$out/again.err"; rc=$?
check "a second create is refused with exit 2" test $rc -eq 2
check "... saying it exists" grep -q "exists; a keystore is never overwritten" "$out/again.err"

# The refused cases: each a copy of the keystore with the mocap's enclave spoilt.
spoilt() {  # name: a fresh copy of the keystore at $out/NAME
  rm -rf "$out/$1"; cp -a "$ks" "$out/$1"; echo "$out/$1/enclaves/mocap"
}
sign_mocap() {  # enclave dir, CA cert, CA key, days
  openssl req -new -key "$1/key.pem" -subj /CN=mocap -out "$1/csr" 2> /dev/null
  openssl x509 -req -in "$1/csr" -CA "$2" -CAkey "$3" -days "$4" -out "$1/cert.pem" 2> /dev/null
}
d=$(spoilt expired)
sign_mocap "$d" "$ks/public/ca.cert.pem" "$ks/private/ca.key.pem" -1
"$cli" keys create "$out/foreign" > /dev/null
d=$(spoilt foreign-ca)
cp "$out/foreign/enclaves/mocap/cert.pem" "$out/foreign/enclaves/mocap/key.pem" "$d/"
d=$(spoilt wrongly-signed)  # a CA of the same name, not the keystore's key
openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$out/impostor.key" 2> /dev/null
ca_subject="/$(openssl x509 -in "$ks/public/ca.cert.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')"
openssl req -new -x509 -key "$out/impostor.key" -subj "$ca_subject" -days 30 -out "$out/impostor.pem"
sign_mocap "$d" "$out/impostor.pem" "$out/impostor.key" 30
d=$(spoilt missing-key); rm "$d/key.pem"
d=$(spoilt forged-permissions)
openssl smime -sign -text -in "$d/permissions.xml" -out "$d/permissions.p7s" -signer "$out/impostor.pem" -inkey "$out/impostor.key"

refused() {  # keystore name, the file named, the reason
  local name="$1" file="$2" reason="$3"
  timeout 30 "$bin/swiftlet_mocap" --domain "$domain" --keystore "$out/$name" --enclave mocap --log-dir "$out/logs" \
    > "$out/$name.mocap.err" 2>&1; local rc=$?
  check "$name: the mocap exits 2 (got $rc)" test $rc -eq 2
  check "$name: the mocap names $file and '$reason'" grep -qF "$out/$name/enclaves/mocap/$file: $reason" "$out/$name.mocap.err"
  timeout 30 "$cli" param get mocap --domain "$domain" --keystore "$out/$name" --enclave mocap --timeout 1 \
    > /dev/null 2> "$out/$name.param.err"; rc=$?
  check "$name: param exits 2 (got $rc)" test $rc -eq 2
  check "$name: param says why" grep -qF "$reason" "$out/$name.param.err"
}
refused expired cert.pem "certificate refused: certificate has expired"
refused foreign-ca cert.pem "certificate refused: unable to get local issuer certificate"
refused wrongly-signed cert.pem "certificate refused: certificate signature failure"
refused missing-key key.pem "missing from the keystore"
refused forged-permissions permissions.p7s "its signature does not verify"
"$bin/swiftlet_mocap" --domain "$domain" --keystore "$ks" --enclave nosuch --log-dir "$out/logs" > "$out/nosuch.err" 2>&1; rc=$?
check "an unknown enclave: exit 2" test $rc -eq 2
check "... naming the ones there are" grep -qF "has no enclave 'nosuch'" "$out/nosuch.err"
finish keys
