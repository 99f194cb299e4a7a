/*
 * standalone_main.c - a main() for fuzz targets without libFuzzer: feeds
 * every file named on the command line, and every file under every directory
 * named (recursively, in sorted order), to LLVMFuzzerTestOneInput, one call
 * per file with a buffer of exactly the file's size (so the sanitizers see
 * any read past the end). This runs a target's seed corpus and its
 * regression inputs as an ordinary ctest test, under any compiler and in the
 * ASan/UBSan build.
 *
 *   fuzz_csv_regress DIR_OR_FILE...
 *
 * Exit status: 0 when every input ran (a crash or sanitizer report ends the
 * process instead), 1 when an input cannot be read or none was found, 2 for
 * usage errors. Each input's path is printed before it runs, so a failure
 * names its input.
 */
#include <dirent.h>
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
/* Optional in a target, as with libFuzzer. */
extern int LLVMFuzzerInitialize(int *argc, char ***argv) __attribute__((weak));

static const char *program = "fuzz-driver";

/* Reads the whole file into a buffer of exactly its size. */
static int read_file(const char *path, uint8_t **data, size_t *size)
{
  FILE *f = fopen(path, "rb");
  if (!f) return -1;
  size_t cap = 4096, n = 0;
  uint8_t *buf = malloc(cap);
  while (buf) {
    n += fread(buf + n, 1, cap - n, f);
    if (n < cap) break;
    uint8_t *bigger = realloc(buf, 2 * cap);
    if (!bigger) {
      free(buf);
      buf = NULL;
      break;
    }
    buf = bigger;
    cap *= 2;
  }
  const int error = !buf ? ENOMEM : ferror(f) ? (errno ? errno : EIO) : 0;
  fclose(f);
  if (error) {
    free(buf);
    errno = error;
    return -1;
  }
  /* exact size: a read past the end is outside the allocation */
  uint8_t *exact = malloc(n ? n : 1);
  if (!exact) {
    free(buf);
    errno = ENOMEM;
    return -1;
  }
  memcpy(exact, buf, n);
  free(buf);
  *data = exact;
  *size = n;
  return 0;
}

static int run_file(const char *path, size_t *count)
{
  uint8_t *data;
  size_t size;
  if (read_file(path, &data, &size) != 0) {
    fprintf(stderr, "%s: %s: cannot read: %s\n", program, path, strerror(errno));
    return -1;
  }
  printf("%s: %s (%zu bytes)\n", program, path, size);
  fflush(stdout);
  LLVMFuzzerTestOneInput(data, size);
  free(data);
  (*count)++;
  return 0;
}

static int not_hidden(const struct dirent *e) { return e->d_name[0] != '.'; }

static int run_path(const char *path, size_t *count)
{
  struct stat st;
  if (stat(path, &st) != 0) {
    fprintf(stderr, "%s: %s: %s\n", program, path, strerror(errno));
    return -1;
  }
  if (!S_ISDIR(st.st_mode)) return run_file(path, count);
  struct dirent **list;
  const int n = scandir(path, &list, not_hidden, alphasort);
  if (n < 0) {
    fprintf(stderr, "%s: %s: cannot list: %s\n", program, path, strerror(errno));
    return -1;
  }
  int status = 0;
  for (int i = 0; i < n; i++) {
    const size_t len = strlen(path) + strlen(list[i]->d_name) + 2;
    char *child = malloc(len);
    if (!child) {
      status = -1;
    } else {
      snprintf(child, len, "%s/%s", path, list[i]->d_name);
      if (run_path(child, count) != 0) status = -1;
      free(child);
    }
    free(list[i]);
  }
  free(list);
  return status;
}

int main(int argc, char **argv)
{
  const char *slash = strrchr(argv[0], '/');
  program = slash ? slash + 1 : argv[0];
  if (argc < 2) {
    fprintf(stderr, "usage: %s DIR_OR_FILE...\n", program);
    return 2;
  }
  if (LLVMFuzzerInitialize) LLVMFuzzerInitialize(&argc, &argv);
  size_t count = 0;
  int status = 0;
  for (int i = 1; i < argc; i++)
    if (run_path(argv[i], &count) != 0) status = 1;
  if (count == 0) {
    fprintf(stderr, "%s: no inputs found\n", program);
    status = 1;
  }
  printf("%s: %zu input%s ran\n", program, count, count == 1 ? "" : "s");
  return status;
}
