// ShellQuote (src/core/shell_quote.h): plain words stay as they are, anything else becomes one
// single-quoted word that bash reads back byte for byte, whatever metacharacters it holds.
#include "src/core/shell_quote.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <vector>

namespace swarmsense {
namespace {

// What `bash -c 'printf %s WORD'` prints for the quoted word: the word as bash's parser sees it.
std::string ThroughBash(const std::string& quoted) {
  int out[2];
  if (::pipe(out) != 0) return "(no pipe)";
  const pid_t child = ::fork();
  if (child == 0) {
    ::dup2(out[1], 1);
    ::close(out[0]);
    const std::string script = "printf %s " + quoted;
    ::execl("/bin/bash", "bash", "--norc", "-c", script.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(out[1]);
  std::string text;
  char buffer[256];
  for (ssize_t n; (n = ::read(out[0], buffer, sizeof(buffer))) > 0;) text.append(buffer, n);
  ::close(out[0]);
  int status = 0;
  ::waitpid(child, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? text : "(bash failed)";
}

TEST(ShellQuote, PlainWordsStayAsTheyAre) {
  EXPECT_EQ(ShellQuote("/data/runs/exp_a-1.2/x"), "/data/runs/exp_a-1.2/x");
  EXPECT_EQ(ShellQuote("dynamic_h3:2"), "dynamic_h3:2");
  EXPECT_EQ(ShellQuote("a+b=c,d@e%f"), "a+b=c,d@e%f");
}

TEST(ShellQuote, EverythingElseIsOneSingleQuotedWord) {
  // by hand: a ' ends the quotes, is escaped, and they start again: it's -> 'it'\''s'
  EXPECT_EQ(ShellQuote(""), "''");
  EXPECT_EQ(ShellQuote("/scratch/a;id"), "'/scratch/a;id'");
  EXPECT_EQ(ShellQuote("it's"), "'it'\\''s'");
  EXPECT_EQ(ShellQuote("a b"), "'a b'");
  EXPECT_EQ(ShellQuote("~/x"), "'~/x'");  // no tilde expansion
  EXPECT_EQ(ShellQuote("#x"), "'#x'");    // no comment
}

TEST(ShellQuote, BashReadsHostileWordsBackUnchanged) {
  const std::vector<std::string> hostile = {"/scratch/a;id",
                                            "a&b",
                                            "a|b",
                                            "a<b",
                                            "a>b",
                                            "a(b)",
                                            "*",
                                            "a?b",
                                            "{a,b}",
                                            "$(id)",
                                            "`id`",
                                            "$HOME",
                                            "${x:-y}",
                                            "a'b",
                                            "'",
                                            "''",
                                            "a\"b",
                                            "a\\b",
                                            "a b\tc",
                                            "line\nbreak",
                                            "!!",
                                            "-n",
                                            "~root",
                                            "#comment",
                                            "a=b c",
                                            "\xc3\xa9t\xc3\xa9",
                                            "; & | < > ( ) * ? { }",
                                            "x;rm -rf /;'\"$(id)\"'"};
  for (const std::string& word : hostile)
    EXPECT_EQ(ThroughBash(ShellQuote(word)), word) << "quoted as " << ShellQuote(word);
}

}  // namespace
}  // namespace swarmsense
