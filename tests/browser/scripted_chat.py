"""A stand-in OpenAI chat-completions server for the browser tests: answers each request with
the next program file given, as a fenced program (the last one again once they run out), on a
free loopback port, which it writes to PORT_FILE once it listens.

    /usr/bin/python3 scripted_chat.py PORT_FILE first.py second.py
"""
import http.server
import json
import sys


def main():
    port_file, programs = sys.argv[1], sys.argv[2:]
    answers = [open(p, encoding="utf-8").read() for p in programs]
    asked = []

    class Chat(http.server.BaseHTTPRequestHandler):
        def do_POST(self):
            self.rfile.read(int(self.headers.get("Content-Length", "0")))
            if not self.path.endswith("/chat/completions"):
                self.send_error(404, "only /v1/chat/completions is served")
                return
            asked.append(self.path)
            text = "```python\n" + answers[min(len(asked), len(answers)) - 1] + "```\n"
            body = json.dumps({
                "id": "chatcmpl-scripted", "object": "chat.completion",
                "choices": [{"index": 0, "finish_reason": "stop",
                             "message": {"role": "assistant", "content": text}}],
                "usage": {"prompt_tokens": 0, "completion_tokens": 0, "total_tokens": 0},
            }).encode()
            self.send_response(200)
            self.send_header("Content-Type", "application/json")
            self.send_header("Content-Length", str(len(body)))
            self.end_headers()
            self.wfile.write(body)

        def log_message(self, *args):
            pass

    server = http.server.HTTPServer(("127.0.0.1", 0), Chat)
    with open(port_file, "w", encoding="utf-8") as f:
        f.write(str(server.server_address[1]))
    server.serve_forever()


if __name__ == "__main__":
    main()
