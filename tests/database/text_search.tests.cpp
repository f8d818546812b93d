// The PostgreSQL catalog's full-text search (text_search.h): tokens and
// tsvectors as FTS5's unicode61 tokenizer makes them, FTS5 queries as
// tsqueries; and, with a PostgreSQL at hand, the peer test: over one corpus,
// PostgreSQL answers every query of a list as SQLite's FTS5 does (the
// SQLite library linked here, an independent implementation of the syntax).
#include "vakhum/database/text_search.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <pqxx/pqxx>

#include "../test_support/postgres.h"
#include "../test_support/skip.h"
#include "vakhum/io/parse_error.h"

namespace vakhum {
namespace {

using Tokens = std::vector<std::string>;

TEST(TextSearch, tokens_are_runs_of_letters_and_digits_in_lower_case) {
  EXPECT_EQ(search_tokens("vakhum_subj006-025jump.pgd"), (Tokens{"vakhum", "subj006", "025jump", "pgd"}));
  EXPECT_EQ(search_tokens("DATA/vakhum_stl/Femur_R.STL"), (Tokens{"data", "vakhum", "stl", "femur", "r", "stl"}));
  EXPECT_EQ(search_tokens("  a\tb  "), (Tokens{"a", "b"}));
  EXPECT_EQ(search_tokens("f\xc3\xa9mur"), (Tokens{"f\xc3\xa9mur"}));  // "fémur": UTF-8 stays whole
  EXPECT_TRUE(search_tokens("_-./ ").empty());
}

TEST(TextSearch, a_vector_holds_each_token_at_its_positions_with_a_gap_between_path_and_words) {
  EXPECT_EQ(search_vector("a/b_a", "c A"), "'a':1,3,6 'b':2 'c':5");
  EXPECT_EQ(search_vector("", "c"), "'c':2");
  EXPECT_EQ(search_vector("", ""), "");
}

TEST(TextSearch, fts5_queries_become_tsqueries_with_fts5s_precedence) {
  EXPECT_EQ(tsquery_of_fts5("jump"), "'jump'");
  EXPECT_EQ(tsquery_of_fts5("Femu*"), "'femu':*");
  EXPECT_EQ(tsquery_of_fts5("femu *"), "'femu':*");
  EXPECT_EQ(tsquery_of_fts5("femur right"), "('femur' & 'right')");
  EXPECT_EQ(tsquery_of_fts5("femur AND right"), "('femur' & 'right')");
  EXPECT_EQ(tsquery_of_fts5("a OR b c"), "('a' | ('b' & 'c'))");      // adjacency binds tightest
  EXPECT_EQ(tsquery_of_fts5("a NOT b c"), "('a' & !('b' & 'c'))");
  EXPECT_EQ(tsquery_of_fts5("a NOT b AND c"), "(('a' & !'b') & 'c')");  // NOT before AND
  EXPECT_EQ(tsquery_of_fts5("a AND b OR c"), "(('a' & 'b') | 'c')");    // AND before OR
  EXPECT_EQ(tsquery_of_fts5("a NOT (b OR c)"), "('a' & !('b' | 'c'))");
  EXPECT_EQ(tsquery_of_fts5("\"femur r\""), "'femur' <-> 'r'");
  EXPECT_EQ(tsquery_of_fts5("femur_r*"), "'femur' <-> 'r':*");
  EXPECT_EQ(tsquery_of_fts5("a* + b"), "'a':* <-> 'b'");
  EXPECT_EQ(tsquery_of_fts5("\"say \"\"hi\"\"\""), "'say' <-> 'hi'");
  EXPECT_EQ(tsquery_of_fts5("and or"), "('and' & 'or')");  // lower case: words
  // An empty phrase matches nothing, and is dropped beside another phrase.
  EXPECT_EQ(tsquery_of_fts5("\"\""), "");
  EXPECT_EQ(tsquery_of_fts5("a \"\""), "'a'");
  EXPECT_EQ(tsquery_of_fts5("\"\" OR a"), "'a'");
  EXPECT_EQ(tsquery_of_fts5("a AND _"), "");
  EXPECT_EQ(tsquery_of_fts5("a NOT \"\""), "'a'");
}

TEST(TextSearch, syntax_errors_and_what_only_fts5_has_are_refused_with_the_query) {
  for (const char* query : {"", "a AND", "NOT a", "(a", "a)", "\"a", "a.b", "a,b", "a OR OR b", "a (b OR c)",
                            "(b OR c) a", "*", "a **"}) {
    EXPECT_THROW(tsquery_of_fts5(query), InputError) << query;
  }
  const auto message = [](const char* query) {
    try {
      tsquery_of_fts5(query);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(message("path:femur"), "full-text query 'path:femur': column filters (path:...) are SQLite FTS5 only");
  EXPECT_EQ(message("-path: femur"), "full-text query '-path: femur': column filters (path:...) are SQLite FTS5 only");
  EXPECT_EQ(message("{path facts}: a"), "full-text query '{path facts}: a': column filters (path:...) are SQLite FTS5 only");
  EXPECT_EQ(message("NEAR(a b)"), "full-text query 'NEAR(a b)': NEAR(...) is SQLite FTS5 only");
  EXPECT_EQ(message("^a"), "full-text query '^a': ^ (a phrase at a column's start) is SQLite FTS5 only");
  EXPECT_EQ(message("a.b"), "full-text query 'a.b': syntax error near \".\"");
  EXPECT_EQ(message("a AND"), "full-text query 'a AND': syntax error near \"\"");
}

// The ids SQLite's FTS5 finds for `query` over (path, words) rows; nullopt
// for a query FTS5 refuses.
std::optional<std::vector<int>> fts5_ids(sqlite3* db, const std::string& query) {
  sqlite3_stmt* select = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db, "SELECT rowid FROM t WHERE t MATCH ? ORDER BY rowid", -1, &select, nullptr),
            SQLITE_OK);
  sqlite3_bind_text(select, 1, query.c_str(), -1, SQLITE_TRANSIENT);
  std::vector<int> ids;
  int rc = 0;
  while ((rc = sqlite3_step(select)) == SQLITE_ROW) ids.push_back(sqlite3_column_int(select, 0));
  sqlite3_finalize(select);
  if (rc != SQLITE_DONE) return std::nullopt;
  return ids;
}

TEST(TextSearch, postgresql_finds_what_sqlite_fts5_finds) {
  if (!test::postgres_available()) VAKHUM_SKIP_OR_FAIL(test::postgres_missing);
  const std::vector<std::pair<std::string, std::string>> corpus = {
      {"a", ""}, {"b", ""}, {"c", ""}, {"a b", ""}, {"a c", ""}, {"b c", ""}, {"a b c", ""}, {"a", "b"},
      {"xa ab", ""}, {"say \"hi\"", ""},
      {"DATA/vakhum_pgd_register/subj006-025.zip/smoothed/vakhum_subj006-025jump.pgd",
       "pgd pgd vakhum_pgd_register subject006 subject025 jump"},
      {"DATA/vakhum_stl/subj006_femur_r_full.zip/femur_r.stl", "mesh stl vakhum_stl subject006 femur right full"},
      {"DOC/VAKHUM-0-How-To-Use.pdf", "doc pdf doc"}};
  sqlite3* lite = nullptr;
  ASSERT_EQ(sqlite3_open(":memory:", &lite), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(lite, "CREATE VIRTUAL TABLE t USING fts5(path, facts)", nullptr, nullptr, nullptr),
            SQLITE_OK);
  const test::PostgresDatabase database;
  pqxx::connection server(database.location());
  pqxx::nontransaction tx(server);
  tx.exec("CREATE TABLE t(id int, search tsvector)");
  for (std::size_t i = 0; i < corpus.size(); ++i) {
    sqlite3_stmt* insert = nullptr;
    sqlite3_prepare_v2(lite, "INSERT INTO t(rowid, path, facts) VALUES (?, ?, ?)", -1, &insert, nullptr);
    sqlite3_bind_int(insert, 1, static_cast<int>(i + 1));
    sqlite3_bind_text(insert, 2, corpus[i].first.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(insert, 3, corpus[i].second.c_str(), -1, SQLITE_TRANSIENT);
    ASSERT_EQ(sqlite3_step(insert), SQLITE_DONE);
    sqlite3_finalize(insert);
    tx.exec_params("INSERT INTO t VALUES ($1, $2::tsvector)", static_cast<int>(i + 1),
                   search_vector(corpus[i].first, corpus[i].second));
  }
  const auto postgres_ids = [&](const std::string& query) {
    std::vector<int> ids;
    const std::string tsquery = tsquery_of_fts5(query);
    if (tsquery.empty()) return ids;
    for (const pqxx::row& row : tx.exec_params("SELECT id FROM t WHERE search @@ $1::tsquery ORDER BY id", tsquery)) {
      ids.push_back(row[0].as<int>());
    }
    return ids;
  };
  // Accepted by both: the same rows.
  for (const char* query :
       {"jump", "femu*", "femur right", "femur AND right", "femur OR jump", "femur NOT right", "\"femur r\"",
        "\"subj006-025\"", "femur_r", "Femur", "FEMUR", "a b OR c", "a OR b c", "a NOT b c", "a NOT b OR c",
        "a AND b OR c", "a OR b AND c", "a NOT b AND c", "c a NOT b", "a NOT (b OR c)", "(a OR b) NOT c",
        "a NOT b NOT c", "a b NOT c d", "\"a b\"", "a + b", "a+b", "a*", "\"a\" \"b\"", "a_b", "x_", "and", "Or",
        "\"a b\"*", "a* b", "a\"b\"", "\"a\"\"b\"", "\"say \"\"hi\"\"\"", "\"\"", "a \"\"", "\"\" OR a", "a AND \"\"",
        "a NOT \"\"", "\"\" NOT a", "a* + b", "a + b*", "\"a b\" + c", "x* OR b", "a *", "a OR b OR c", "025*",
        "vakhum_stl", "NEAR", "(a)", "((a OR b)) AND c", "doc", "how to use", "\"how to\"", "\"a b c\"",
        "\"vakhum 0\"", "subject006 subject025", "pdf OR mesh NOT femur"}) {
    const auto expected = fts5_ids(lite, query);
    ASSERT_TRUE(expected) << "FTS5 refuses " << query << ": " << sqlite3_errmsg(lite);
    EXPECT_EQ(postgres_ids(query), *expected) << query;
  }
  // Refused by both.
  for (const char* query : {"a AND", "NOT a", "(a", "a)", "\"a", "a.b", "a,b", "a OR OR b", "a (b OR c)",
                            "(b OR c) a", "a **", "subj006-025", "025jump.pgd"}) {
    EXPECT_FALSE(fts5_ids(lite, query)) << "FTS5 takes " << query;
    EXPECT_THROW(postgres_ids(query), InputError) << query;
  }
  sqlite3_close(lite);
}

}  // namespace
}  // namespace vakhum
