#!/usr/bin/env bash
# make install and make uninstall, with a manifest of what was installed.
#   install.sh DESTDIR MANIFEST DIR MODE FILE...   copies each FILE into
#       DESTDIR/DIR with MODE and adds to DESTDIR/MANIFEST every file it wrote
#       ("f PATH") and every directory it had to create ("d PATH")
#   install.sh --uninstall DESTDIR MANIFEST        removes the files listed
#       (the manifest among them), then the listed directories left empty
# Paths in the manifest are as installed, without DESTDIR.
set -eu
say() { echo "install.sh: $*" >&2; }

# mkdirs DIR: creates DESTDIR/DIR and its missing parents, listing each.
mkdirs() {
    [ -d "$dest$1" ] && return 0
    [ "$1" = / ] && { mkdir -p "$dest"; return 0; } # DESTDIR itself: staging, not listed
    mkdirs "$(dirname "$1")"
    mkdir "$dest$1"
    echo "d $1" >> "$list"
}

if [ "${1-}" = --uninstall ]; then
    [ $# -eq 3 ] || { say "usage: install.sh --uninstall DESTDIR MANIFEST"; exit 2; }
    dest=$2 manifest=$3
    [ -f "$dest$manifest" ] || { say "nothing to uninstall: no $dest$manifest"; exit 0; }
    entries=$(cat "$dest$manifest")
    printf '%s\n' "$entries" | sed -n 's/^f //p' | while IFS= read -r f; do rm -f "$dest$f"; done
    # deepest first: a directory after the ones inside it
    printf '%s\n' "$entries" | sed -n 's/^d //p' | sort -r | while IFS= read -r d; do
        rmdir "$dest$d" 2>/dev/null || true
    done
    exit 0
fi
[ $# -ge 4 ] || { say "usage: install.sh DESTDIR MANIFEST DIR MODE FILE..."; exit 2; }
dest=$1 manifest=$2 dir=$3 mode=$4
shift 4
case $manifest in /*) ;; *) say "the manifest's path must be absolute: $manifest"; exit 2 ;; esac
case $dir in /*) ;; *) say "the directory must be absolute: $dir"; exit 2 ;; esac
list=$(mktemp); trap 'rm -f "$list"' EXIT
cat "$dest$manifest" 2>/dev/null > "$list" || true # what earlier installs listed
mkdirs "$(dirname "$manifest")"
mkdirs "$dir"
for f in "$@"; do
    install -m "$mode" "$f" "$dest$dir/"
    echo "f $dir/$(basename "$f")" >> "$list"
done
echo "f $manifest" >> "$list"
sort -u "$list" > "$dest$manifest"
