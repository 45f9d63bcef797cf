"""Every OGC document the service returns validates against the published OGC schemas."""
import json
import sys
import unittest
import urllib.parse
import urllib.request

import ogc_schemas
import service_client

SCENARIO = {}  # a scenario the server under test accepts and finishes quickly


class OgcDocuments(service_client.ServerCase):
    def get(self, path, status=200):
        response = self.server.request("GET", path)
        self.assertEqual(response.status, status, response.body)
        return response.json()

    def assertLinksNameThisServer(self, links):
        """A client follows an href as it is (owslib's api() does): each one is absolute."""
        for link in links:
            self.assertTrue(link["href"].startswith(self.server.url + "/"), link)

    def test_landing_page(self):
        page = self.get("/")
        ogc_schemas.validate(page, "landingPage.yaml")
        rels = {link["rel"] for link in page["links"]}
        self.assertIn("service-desc", rels)
        self.assertIn("http://www.opengis.net/def/rel/ogc/1.0/conformance", rels)
        self.assertLinksNameThisServer(page["links"])

    def test_service_desc_link_leads_to_the_openapi_document(self):
        """As owslib's api() finds and fetches it: by rel and type, then the href as it is."""
        openapi_json = "application/vnd.oai.openapi+json;version=3.0"
        links = self.get("/")["links"]
        href = next(link["href"] for link in links
                    if link["rel"] == "service-desc" and link["type"] == openapi_json)
        self.assertEqual(urllib.parse.urljoin(self.server.url + "/", href), href)
        with urllib.request.urlopen(href, timeout=30) as reply:
            self.assertEqual(reply.headers["Content-Type"], openapi_json)
            document = json.load(reply)
        self.assertTrue(document["openapi"].startswith("3.0"))
        self.assertIn("/processes/{processID}/execution", document["paths"])

    def test_links_carry_the_host_header_only_when_it_is_plain(self):
        for host, base in [("example.org:8443", "http://example.org:8443"),
                           ("[::1]:8080", "http://[::1]:8080"),
                           ("", ""), ("evil.example/phish", ""), ("user@evil.example", ""),
                           ('evil.example"><script>', ""), ("evil.example:80:81", ""),
                           ("a b", "")]:
            with self.subTest(host=host):
                page = self.server.request("GET", "/", headers={"Host": host}).json()
                self.assertEqual(page["links"][0]["href"], base + "/")

    def test_conformance(self):
        document = self.get("/conformance")
        ogc_schemas.validate(document, "confClasses.yaml")
        self.assertIn("http://www.opengis.net/spec/ogcapi-processes-1/1.0/conf/core",
                      document["conformsTo"])

    def test_process_list_and_description(self):
        processes = self.get("/processes")
        ogc_schemas.validate(processes, "processList.yaml")
        self.assertEqual([p["id"] for p in processes["processes"]], ["slope-sph"])
        description = self.get("/processes/slope-sph")
        ogc_schemas.validate(description, "process.yaml")
        self.assertLinksNameThisServer(processes["links"] + description["links"])
        self.assertTrue(description["inputs"])
        self.assertEqual(set(description["outputs"]), {"result.h5", "result.xdmf", "summary.json",
                                                       "final.png", "displacement.png", "monitors.png", "energy.png"})

    def test_status_documents_through_a_whole_run(self):
        created = self.server.request("POST", "/processes/slope-sph/execution",
                                      {"inputs": SCENARIO}, {"Prefer": "respond-async"})
        self.assertEqual(created.status, 201, created.body)
        ogc_schemas.validate(created.json(), "statusInfo.yaml")
        self.assertLinksNameThisServer(created.json()["links"])
        job_id = created.json()["jobID"]
        self.assertEqual(created.json()["id"], job_id)
        seen = set()

        def finished():
            document = self.server.job(job_id)
            ogc_schemas.validate(document, "statusInfo.yaml")
            seen.add(document["status"])
            return document["status"] == "successful"

        self.server.wait_until(finished, "the job to finish")
        self.assertIn("successful", seen)
        results = self.get("/jobs/%s/results" % job_id)
        ogc_schemas.validate(results, "results.yaml")
        self.assertLinksNameThisServer(results.values())
        job_list = self.get("/jobs?limit=5")
        ogc_schemas.validate(job_list, "jobList.yaml")
        self.assertLinksNameThisServer(job_list["links"])

    def test_exceptions(self):
        for method, path, body in [("GET", "/jobs/no-such-job", None),
                                   ("GET", "/processes/other", None),
                                   ("POST", "/jobs", "{not json"),
                                   ("DELETE", "/processes", None)]:
            response = self.server.request(method, path, body)
            self.assertGreaterEqual(response.status, 400)
            self.assertEqual(response.header("Content-Type"), "application/problem+json")
            ogc_schemas.validate(response.json(), "exception.yaml")

    def test_dismissed_job_status(self):
        created = self.server.request("POST", "/jobs", SCENARIO).json()
        dismissed = self.server.request("DELETE", "/jobs/" + created["jobID"])
        self.assertEqual(dismissed.status, 200)
        ogc_schemas.validate(dismissed.json(), "statusInfo.yaml")
        self.assertEqual(dismissed.json()["status"], "dismissed")
        # The answer came before the solver stopped: the status once it has.
        service_client.assert_stopped_after_dismissal(self, self.server, created["jobID"])
        ogc_schemas.validate(self.get("/jobs/" + created["jobID"]), "statusInfo.yaml")


def main(argv, scenario):
    global SCENARIO
    service_client.ServerCase.command, SCENARIO = service_client.command_from_argv(argv), scenario
    unittest.main(module="ogc_documents_test", argv=argv[:1], verbosity=2)


if __name__ == "__main__":
    import ogc_documents_test  # the tests live in the module, not in __main__
    ogc_documents_test.main(sys.argv, {"steps": 20, "step_ms": 5})
