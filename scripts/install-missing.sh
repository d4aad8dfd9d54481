# Sourced by setup.sh and slurm-cluster.sh: install_missing WHO PACKAGE... installs, from Debian,
# those of the packages that are not installed yet, saying so as WHO. Needs root if any is missing.
install_missing() {
  local who=$1 missing=() p
  shift
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "$who: installing ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y --no-install-recommends "${missing[@]}"
  fi
}
