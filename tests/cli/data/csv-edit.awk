# csv-edit.awk - one edit of a tetherbench CSV for the cli tests (SETUP):
#   awk -v op=OP [-v name=NAME] [-v value=V] [-v row=K] -f csv-edit.awk IN > OUT
# op:
#   drop-meta     remove the metadata line '# NAME: ...'
#   set-meta      '# NAME: VALUE' (the line must exist)
#   drop-column   remove the column NAME
#   rename-column the column NAME becomes VALUE (awk -v reads \033 as ESC)
#   set-column    every row's fields in columns matching the regex NAME: VALUE
#   set-field     the field of column NAME in data row ROW (1 = first): VALUE
#   shift-t       add VALUE to every t
#   shift-row-t   add VALUE to the t of data row ROW
#   wide          (no input: use /dev/null) the header of case NAME with
#                 VALUE columns after t
BEGIN {
  FS = ","
  OFS = ","
  if (op == "wide") {
    printf "# tetherbench-csv: 1\n# case: %s\nt", name
    for (i = 1; i <= value; i++) printf ",c%d", i
    printf "\n0"
    for (i = 1; i <= value; i++) printf ",0"
    printf "\n"
    exit
  }
  header = 0
  rows = 0
}
/^#/ {
  if (op == "drop-meta" && index($0, "# " name ": ") == 1) next
  if (op == "set-meta" && index($0, "# " name ": ") == 1) $0 = "# " name ": " value
  print
  next
}
!header {
  header = 1
  for (i = 1; i <= NF; i++) {
    col[i] = $i
    if ($i == name) target = i
  }
  if (op == "drop-column" || op == "rename-column" || op == "set-field") {
    if (!target) {
      print "csv-edit.awk: no column " name > "/dev/stderr"
      exit 2
    }
  }
  if (op == "rename-column") $target = value
}
header && !/^t,/ {
  rows++
  if (op == "set-column")
    for (i = 1; i <= NF; i++)
      if (col[i] ~ name) $i = value
  if (op == "set-field" && rows == row) $target = value
  if (op == "shift-t") $1 = $1 + value
  if (op == "shift-row-t" && rows == row) $1 = $1 + value
}
{
  if (op == "drop-column") {
    line = ""
    for (i = 1; i <= NF; i++)
      if (i != target) line = line (line == "" ? "" : ",") $i
    print line
  } else {
    print
  }
}
